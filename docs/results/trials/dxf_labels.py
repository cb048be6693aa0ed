#!/usr/bin/env python3
# Usage: for each DXF in ../shared/data/dxf, `seamnet predict F -o DIR/<stem>.json` (spaces in the stem as _), then
#   python3 dxf_labels.py DIR [DIR …]
# Plausibility of predicted labels on the DXF exports, by piece name (our reading of the names).
import json, sys, re
truth = {
 'GLX0924S16_NEW': {'GLX0924S16_NEW_FR': 'front', 'GLX0924S16_NEW_BK': 'back', 'GLX0924S16_NEWSBIN': 'band'},
 'GMH1004F15-2': {'GMH1004FFA': 'front', 'GMH1004FBA': 'back', 'GMH1004FSL': 'sleeve', 'GMH1004FSL_mirror': 'sleeve',
                  'GMH1004FSS': 'sleeve', 'GMH1004FSS_mirror': 'sleeve', 'GMH1004FNR': 'band', 'GMH1004FRN': 'band'},
 'GMH1006F18_AAMA': {'GMH1006FFR': 'front', 'GMH1006FBK': 'back', 'GMH1006FSL': 'sleeve', 'GMH1006FSL_mirror': 'sleeve',
                     'GMH1006FLS': 'sleeve', 'GMH1006FRN': 'band', 'GMH1006FNR': 'band'},
 'GMX731XS17_AAMA': {'GMX731XS17FR': 'front', 'GMX731XS17BK': 'back'},
 'ORILEGWB_AAMA': {'ORILEG WB WB': 'band'},
 'WM_SLIM_TANK': {'TANK_SR_FR': 'front', 'TANK_SR_BK': 'back'},
 'annotation': {'GMG1016S19-FR': 'front', 'GMG1016S19-FR CO 1': 'front', 'GMG1016S19-BK': 'back',
                'GMG1016S19-SS': 'sleeve', 'GMG1016S19-ST': 'sleeve', 'GMG1016S19-CU': 'band'},
 'clo-pattern': {'11': 'front', '37': 'front', '7': 'back', '38': 'back', '36': 'sleeve', '39': 'sleeve'},
 'drill-holes': {'SS17_M POLO REG FR': 'front', 'SS17_M POLO REG BK': 'back', 'SS17_M POLO REG SL1': 'sleeve',
                 'SS17_M POLO REG SL1_mirror': 'sleeve', 'SS17_M POLO REG CO': 'band'},
 'simple': {'C-S1615WWO206-F': 'front', 'C-S1615WWO206-B': 'back', 'C-S1615WWO206-NB': 'band', 'C-S1615WWO206-AB': 'band'},
}
family = {'front': ('bodice_f', 'bodice_b'), 'back': ('bodice_f', 'bodice_b'), 'sleeve': ('sleeve_l', 'sleeve_r'),
          'band': ('collar', 'waistband')}
exact = {'front': ('bodice_f',), 'back': ('bodice_b',), 'sleeve': ('sleeve_l', 'sleeve_r'), 'band': ('collar', 'waistband')}
for d in sys.argv[1:]:
    fam = ex = n = 0
    per = {}
    for f, pieces in truth.items():
        lab = json.load(open(f'{d}/{f}.json'))['seamnet']['panels']
        for name, t in pieces.items():
            l = lab[name]['label']; n += 1
            fam += l in family[t]; ex += l in exact[t]
            per.setdefault(t, [0, 0, 0]); per[t][0] += 1; per[t][1] += l in family[t]; per[t][2] += l in exact[t]
    print(d, f'{n} pieces: right kind {fam}, exact {ex};', ', '.join(f'{k} {v[1]}/{v[0]} (exact {v[2]})' for k, v in per.items()))
