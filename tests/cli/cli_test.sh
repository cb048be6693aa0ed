#!/usr/bin/env bash
# Runs the seamnet binary as a user would: exit codes, messages, and no partial output on failure.
# Usage: cli_test.sh path/to/seamnet tests/data
set -u
BIN="$1"
DATA="$2"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
pass=0
fail=0

check() {  # check NAME EXPECTED_RC COMMAND… ; output in $TMP/out
  local name="$1" want="$2"
  shift 2
  "$@" >"$TMP/out" 2>&1
  local rc=$?
  if [ "$rc" -eq "$want" ]; then pass=$((pass + 1)); else
    fail=$((fail + 1)); echo "FAIL $name: exit $rc, wanted $want"; sed 's/^/    /' "$TMP/out" | head -20
  fi
}
expect_output() {  # expect_output NAME TEXT
  if grep -qF -- "$2" "$TMP/out"; then pass=$((pass + 1)); else
    fail=$((fail + 1)); echo "FAIL $1: output lacks '$2'"; sed 's/^/    /' "$TMP/out" | head -20
  fi
}
expect_absent() {  # expect_absent NAME PATH
  if [ ! -e "$2" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1: $2 was left behind"; fi
}
has_command() { "$BIN" --help 2>/dev/null | grep -qE "^  $1( |$)"; }
predict_unchanged() {  # predict_unchanged NAME FLAG WHY: skirt_dart predicted with FLAG gives $TMP/pred.json
  check "$1" 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/$1.json" "$2" -j 1
  cmp -s "$TMP/pred.json" "$TMP/$1.json" && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL $1: output differs $3"; }
}

check version 0 "$BIN" --version
expect_output version "seamnet"
# Without the threading variables the binary sets them and runs itself again (main.cpp).
check version-bare-env 0 env -u OMP_WAIT_POLICY -u OPENBLAS_NUM_THREADS "$BIN" --version
expect_output version-bare-env "seamnet"
check no-subcommand 106 "$BIN"

check info-good 0 "$BIN" info "$DATA/gc/two_panels.json"
expect_output info-good "2 panels, 2 stitches"
expect_output info-good "front skirt"

# A bad pattern: the message names the file and the element.
sed 's/"endpoints": \[2, 3\]/"endpoints": [2, 9]/' "$DATA/gc/two_panels.json" >"$TMP/bad.json"
check info-grain 0 "$BIN" info "$DATA/dxf/entities_english.dxf"
expect_output info-grain "grain"
expect_output info-grain "90°"
check info-bad 1 "$BIN" info "$TMP/bad.json"
expect_output info-bad "$TMP/bad.json: pattern.panels.front.edges[2].endpoints[1]: vertex index 9 out of range"
check info-missing 1 "$BIN" info "$TMP/nope.json"
expect_output info-missing "no such file"
printf '\x00\x01garbage' >"$TMP/garbage.json"
check info-garbage 1 "$BIN" info "$TMP/garbage.json"
expect_output info-garbage "invalid JSON"
check info-unknown-format 1 "$BIN" info "$TMP/out"
expect_output info-unknown-format "unsupported format"

# stats: counts what it can read, lists what it cannot, exits non-zero when anything failed.
mkdir -p "$TMP/corpus"
cp "$DATA/gc/two_panels.json" "$DATA/gc/skirt_2021.json" "$TMP/corpus/"
check stats-good 0 "$BIN" stats "$TMP/corpus" --json "$TMP/stats.json"
expect_output stats-good "patterns read      2 (0 failed)"
test -s "$TMP/stats.json" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL stats-json: no JSON written"; }
cp "$TMP/bad.json" "$TMP/corpus/"
check stats-bad 1 "$BIN" stats "$TMP/corpus"
expect_output stats-bad "FAILED $TMP/corpus/bad.json"
check stats-not-a-folder 1 "$BIN" stats "$TMP/none"

if has_command render; then
  check render-svg 0 "$BIN" render "$DATA/gc/two_panels.json" -o "$TMP/r.svg"
  test -s "$TMP/r.svg" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL render-svg: empty"; }
  check render-png 0 "$BIN" render "$DATA/gc/two_panels.json" -o "$TMP/r.png"
  check render-bad 1 "$BIN" render "$TMP/bad.json" -o "$TMP/bad.svg"
  expect_absent render-bad "$TMP/bad.svg"
  check render-bad-ext 1 "$BIN" render "$DATA/gc/two_panels.json" -o "$TMP/r.gif"
  expect_absent render-bad-ext "$TMP/r.gif"
fi
if has_command convert; then
  check convert-bad 1 "$BIN" convert "$TMP/bad.json" -o "$TMP/c.json"
  expect_absent convert-bad "$TMP/c.json"
  # The training augmentation, for a look: front halves joined into one piece, stitches kept.
  check convert-join-halves 0 "$BIN" convert "$DATA/raster/front_halves.json" -o "$TMP/joined.json" --join-halves
  expect_output convert-join-halves "2 panels, 2 stitches (1 pair of halves joined)"
  check convert-cut 0 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/cut.json" --cut 1
  expect_output convert-cut "5 panels, 9 stitches (2 panels cut)"
  check convert-cut-range 105 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/cut2.json" --cut 2
  expect_absent convert-cut-range "$TMP/cut2.json"
  # Constructions the corpus lacks, for training copies and evaluation sets: godets and tiers.
  check convert-godets 0 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/godets.json" --godets
  expect_output convert-godets "6 panels, 11 stitches (3 godet inserts added)"
  check convert-godets-info 0 "$BIN" info "$TMP/godets.json"
  expect_output convert-godets-info "godet_front_0"
  check convert-tiers 0 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/tiers.json" --tiers
  expect_output convert-tiers "5 panels, 9 stitches (2 tier pieces added)"
  check convert-tiers-none 0 "$BIN" convert "$DATA/raster/front_halves.json" -o "$TMP/tiers0.json" --tiers
  expect_output convert-tiers-none "(0 tier pieces added)"
  # GarmentCode's own GodetSkirt: straight, level hems filled with cuts, one insert piece for all.
  check convert-godet-skirt 0 "$BIN" convert "$DATA/gc/two_panels.json" -o "$TMP/godet_skirt.json" --godet-skirt
  expect_output convert-godet-skirt "6 panels, 10 stitches (4 godet inserts added)"
  check convert-godet-skirt-curved 0 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/godet_skirt0.json" --godet-skirt
  expect_output convert-godet-skirt-curved "(0 godet inserts added)"
  check convert-godet-skirt-and-godets 108 "$BIN" convert "$DATA/gc/two_panels.json" -o "$TMP/gsg.json" --godet-skirt --godets
  expect_absent convert-godet-skirt-and-godets "$TMP/gsg.json"
  # GarmentCode's SkirtLevels: 1-5 levels of one depth, each gathered onto the one above.
  check convert-levels 0 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/levels.json" --levels --seed 2
  expect_output convert-levels "tier pieces added)"
  check convert-levels-and-tiers 108 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/lt.json" --levels --tiers
  expect_absent convert-levels-and-tiers "$TMP/lt.json"
  check convert-godets-and-tiers 108 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/gt.json" --godets --tiers
  expect_absent convert-godets-and-tiers "$TMP/gt.json"
  # The pattern as `eval stitches --anonymise 3` scores it: shuffled, renamed, stitches kept.
  check convert-anonymise 0 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/anon.json" --anonymise 3
  check convert-anonymise-info 0 "$BIN" info "$TMP/anon.json"
  expect_output convert-anonymise-info "panel_0"
  check convert-anonymise-again 0 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/anon2.json" --anonymise 3
  cmp -s "$TMP/anon.json" "$TMP/anon2.json" && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL convert-anonymise-again: the same seed wrote another order"; }
  # Without the vertices GarmentCode split edges at (the waistband's), as held-out runs give it.
  check convert-merge-splits 0 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/merged.json" --merge-splits
  expect_output convert-merge-splits "3 panels, 0 stitches"
  check convert-merge-splits-info 0 "$BIN" info "$TMP/merged.json"
  grep -Eq '^  wb +4 ' "$TMP/out" && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL convert-merge-splits-info: the waistband kept its split edge"; }
  check convert-anonymise-bad 105 "$BIN" convert "$DATA/raster/skirt_dart.json" -o "$TMP/anon3.json" --anonymise -2
  expect_absent convert-anonymise-bad "$TMP/anon3.json"
fi
if has_command raster; then
  check raster-good 0 "$BIN" raster "$DATA/gc/two_panels.json" -o "$TMP/raster" --res 32
  ls "$TMP"/raster/*.png >/dev/null 2>&1 && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL raster-good: no PNGs"; }
  check raster-bad 1 "$BIN" raster "$TMP/bad.json" -o "$TMP/raster_bad"
  expect_absent raster-bad "$TMP/raster_bad"
fi
if has_command dataset; then
  # A usage error (CLI11 validates the folder): exit 105, nothing written.
  check dataset-not-a-corpus 105 "$BIN" dataset build --in "$TMP/none" --out "$TMP/cache"
  expect_absent dataset-not-a-corpus "$TMP/cache"
fi
if has_command train; then
  check train-no-cache 1 "$BIN" train topology --cache "$TMP/nocache" --out "$TMP/t.pt"
  expect_output train-no-cache "$TMP/nocache"
  expect_absent train-no-cache "$TMP/t.pt"
  # A tiny run end to end: cache → train 1 epoch → eval with JSON.
  check dataset-tiny 0 "$BIN" dataset build --in "$DATA/raster/corpus" --out "$TMP/tiny" --res 32 --samples 32 -q
  printf '{"seed":1,"val_fraction":0.5,"train":["tiny_a"],"val":["tiny_b"]}' >"$TMP/split.json"
  check dataset-tiny-split 0 "$BIN" dataset build --in "$DATA/raster/corpus" --out "$TMP/tiny" --res 32 --samples 32 --split "$TMP/split.json" -q
  # --joined adds nothing here (no halves sewn along a straight edge in the tiny corpus).
  check dataset-tiny-joined 0 "$BIN" dataset build --in "$DATA/raster/corpus" --out "$TMP/tiny_joined" --res 32 --samples 32 --split "$TMP/split.json" --joined
  expect_output dataset-tiny-joined "train.snc: 1 garments"
  # Styled training copies: tiny_a's skirt takes godets, tiers and levels (its hem is no GodetSkirt base).
  check dataset-tiny-styles 0 "$BIN" dataset build --in "$DATA/raster/corpus" --out "$TMP/tiny_styles" --res 32 --samples 32 \
    --split "$TMP/split.json" --godets 1 --tiers 1 --godet-skirt 1 --levels 1
  expect_output dataset-tiny-styles "(1 copies with godets) (1 copies with tiers) (1 SkirtLevels copies)"
  expect_output dataset-tiny-styles "train.snc: 4 garments"
  check dataset-levels-range 105 "$BIN" dataset build --in "$DATA/raster/corpus" --out "$TMP/tiny_bad" --levels 1.5 -q
  check train-tiny 0 "$BIN" train topology --cache "$TMP/tiny" --out "$TMP/t.pt" --epochs 1 --width-mult 0.25 --depth-mult 0.25 --hidden-dim 16 --head-dim 4 -j 1 -q
  expect_output train-tiny "LA(%)"
  check eval-topology 0 "$BIN" eval topology --cache "$TMP/tiny" --model "$TMP/t.pt" --json "$TMP/t.json" -j 1 \
    --panels-csv "$TMP/panels.csv"
  expect_output eval-topology "E-F1"
  expect_output eval-topology "LA~(%)"
  head -1 "$TMP/panels.csv" | grep -q '^garment,panel,label,predicted,p_predicted,p_collar' \
    && [ "$(wc -l <"$TMP/panels.csv")" -gt 1 ] && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL eval-topology: panels CSV missing or malformed"; }
  [ -s "$TMP/t.json" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL eval-topology: no JSON"; }
  # Stage 2 on the same tiny cache, with the exclusivity term; then its evaluation.
  check train-seam-tiny 0 "$BIN" train seam --cache "$TMP/tiny" --out "$TMP/s.pt" --pretrain-epochs 1 --epochs 1 \
    --widths 4 8 --exclusive-weight 1 --pos-weight 2 --false-pair-ratio 1 -j 1 -q
  expect_output train-seam-tiny "PixelDice"
  check eval-seam-tiny 0 "$BIN" eval seam --cache "$TMP/tiny" --model "$TMP/s.pt" --json "$TMP/s.json" -j 1
  [ -s "$TMP/s.json" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL eval-seam-tiny: no JSON"; }
  # A warm restart from that model; the architecture must match, else nothing is written.
  check train-seam-init 0 "$BIN" train seam --cache "$TMP/tiny" --out "$TMP/s3.pt" --init "$TMP/s.pt" \
    --pretrain-epochs 0 --epochs 1 --widths 4 8 -j 1
  expect_output train-seam-init "starting from the weights of $TMP/s.pt"
  check train-seam-copy-weight 0 "$BIN" train seam --cache "$TMP/tiny_joined" --out "$TMP/s7.pt" --init "$TMP/s.pt" \
    --pretrain-epochs 0 --epochs 1 --widths 4 8 -j 1 --copy-weight 0.5
  expect_output train-seam-copy-weight "made copies weighted 0.5"
  check train-seam-copy-weight-bad 105 "$BIN" train seam --cache "$TMP/tiny_joined" --out "$TMP/s8.pt" \
    --pretrain-epochs 0 --epochs 1 --widths 4 8 -j 1 --copy-weight 0
  expect_absent train-seam-copy-weight-bad "$TMP/s8.pt"
  check train-seam-init-mismatch 1 "$BIN" train seam --cache "$TMP/tiny" --out "$TMP/s4.pt" --init "$TMP/s.pt" \
    --pretrain-epochs 0 --epochs 1 --widths 4 8 16 -j 1 -q
  expect_output train-seam-init-mismatch "differ from the requested"
  expect_absent train-seam-init-mismatch "$TMP/s4.pt"
  expect_absent train-seam-init-mismatch "$TMP/s4.pt.csv"
  # Training as at inference: the tiny topology model's labels and candidate pairs.
  check train-seam-stage1 0 "$BIN" train seam --cache "$TMP/tiny" --out "$TMP/s5.pt" --stage1-model "$TMP/t.pt" \
    --pretrain-epochs 0 --epochs 1 --widths 4 8 -j 1
  expect_output train-seam-stage1 "stage 1"
  check train-seam-stage1-not-topology 1 "$BIN" train seam --cache "$TMP/tiny" --out "$TMP/s6.pt" --stage1-model "$TMP/s.pt" \
    --pretrain-epochs 0 --epochs 1 --widths 4 8 -j 1 -q
  expect_output train-seam-stage1-not-topology "$TMP/s.pt"
  expect_absent train-seam-stage1-not-topology "$TMP/s6.pt"
  check train-seam-bad-weight 105 "$BIN" train seam --cache "$TMP/tiny" --out "$TMP/s2.pt" --exclusive-weight -1
  expect_output train-seam-bad-weight "--exclusive-weight"
  expect_absent train-seam-bad-weight "$TMP/s2.pt"
  echo "not a model" >"$TMP/bad.pt"
  check eval-bad-model 1 "$BIN" eval topology --cache "$TMP/tiny" --model "$TMP/bad.pt" --json "$TMP/bad.json.out"
  expect_output eval-bad-model "bad.pt"
  expect_absent eval-bad-model "$TMP/bad.json.out"
  # The learned cluster matcher: fits on ground-truth seams; unreadable patterns are skipped by name.
  printf '{"train":["two_panels","skirt_2021","bad"],"val":["two_panels"]}' >"$TMP/msplit.json"
  mkdir -p "$TMP/mdata" && cp "$DATA"/gc/*.json "$TMP/mdata/" && echo '{"pattern": {' >"$TMP/mdata/bad.json"
  check train-matcher 0 "$BIN" train matcher --data "$TMP/mdata" --split "$TMP/msplit.json" --out "$TMP/m.json" -j 2 -q
  expect_output train-matcher "assignment accuracy learned"
  expect_output train-matcher "skipped $TMP/mdata/bad.json"
  check eval-matcher 0 "$BIN" eval stitches --data "$DATA/gc" --oracle --matcher "$TMP/m.json"
  expect_output eval-matcher "cluster matcher: $TMP/m.json"
  # Anonymised (shuffled, renamed) patterns score the same through the oracle.
  check eval-oracle-plain 0 "$BIN" eval stitches --data "$DATA/gc" --oracle --matcher "$TMP/m.json"
  grep "point correspondence" "$TMP/out" >"$TMP/plain.txt"
  check eval-oracle-anonymised 0 "$BIN" eval stitches --data "$DATA/gc" --oracle --matcher "$TMP/m.json" --anonymise 3
  grep "point correspondence" "$TMP/out" | cmp -s - "$TMP/plain.txt" && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL eval-oracle-anonymised: scores differ from the file order's"; }
  check eval-oracle-merged 0 "$BIN" eval stitches --data "$DATA/gc" --oracle --matcher "$TMP/m.json" --merge-splits
  check eval-by-names 0 "$BIN" eval stitches --data "$DATA/gc" --oracle --matcher "$TMP/m.json" --by-names --json "$TMP/bn.json"
  expect_output eval-by-names "by panel-name kinds"
  grep -q '"garments_by_names"' "$TMP/bn.json" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL eval-by-names: no garments_by_names in the JSON"; }
  grep -q '"garments_pairs"' "$TMP/bn.json" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL eval-by-names: no garments_pairs in the JSON"; }
  grep "point correspondence" "$TMP/out" | cmp -s - "$TMP/plain.txt" && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL eval-oracle-merged: scores differ from the file's own edges'"; }
  check eval-json 0 "$BIN" eval stitches --data "$DATA/gc" --oracle --matcher "$TMP/m.json" --json "$TMP/ev.json"
  grep -q '"garments_interchangeable"' "$TMP/ev.json" && grep -q '"garments"' "$TMP/ev.json" && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL eval-json: per-garment scores missing"; }
  check eval-anonymise-negative 105 "$BIN" eval stitches --data "$DATA/gc" --oracle --anonymise -1
  echo '{"format":"seamnet-cluster-matcher","version":1,"mean":[0]}' >"$TMP/badm.json"
  check eval-bad-matcher 1 "$BIN" eval stitches --data "$DATA/gc" --oracle --matcher "$TMP/badm.json"
  expect_output eval-bad-matcher "badm.json: field \"mean\""
  printf '{"train":["bad"],"val":[]}' >"$TMP/msplit2.json"
  check train-matcher-unreadable 1 "$BIN" train matcher --data "$TMP/mdata" --split "$TMP/msplit2.json" --out "$TMP/m2.json" -q
  expect_absent train-matcher-unreadable "$TMP/m2.json"
fi
# predict needs the shipped models (models/ beside the build folder, found by the binary itself).
if has_command predict && [ -f "$DATA/../../models/topology.pt" ] && [ -f "$DATA/../../models/seam.pt" ]; then
  check predict-good 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred.json" --svg "$TMP/pred.svg" -j 1
  expect_output predict-good "seams"
  grep -q '"stitches"' "$TMP/pred.json" && grep -q '"seamnet"' "$TMP/pred.json" && [ -s "$TMP/pred.svg" ] \
    && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL predict-good: output incomplete"; }
  check predict-reads-output 0 "$BIN" info "$TMP/pred.json"
  # eval stitches finds the shipped models as predict does, from any working folder.
  ABS_BIN="$(cd "$(dirname "$BIN")" && pwd)/$(basename "$BIN")"
  ABS_DATA="$(cd "$DATA" && pwd)"
  check eval-default-models-elsewhere 0 bash -c "cd '$TMP' && '$ABS_BIN' eval stitches --data '$ABS_DATA/gc' --limit 1"
  expect_output eval-default-models-elsewhere "point F1"
  # train average: the mean of models of one kind; mixed kinds, missing and garbage files refused.
  M="$DATA/../../models"
  check train-average 0 "$BIN" train average "$M/topology.pt" "$M/topology.pt" -o "$TMP/avg.pt"
  expect_output train-average "averaged 2 topology models"
  check train-average-reads 0 "$BIN" train average "$TMP/avg.pt" "$M/topology.pt" -o "$TMP/avg2.pt"
  check train-average-mixed 1 "$BIN" train average "$M/topology.pt" "$M/seam.pt" -o "$TMP/avg_mixed.pt"
  expect_output train-average-mixed "seam.pt"
  expect_absent train-average-mixed "$TMP/avg_mixed.pt"
  check train-average-missing 1 "$BIN" train average "$M/seam.pt" "$TMP/nope.pt" -o "$TMP/avg_missing.pt"
  expect_absent train-average-missing "$TMP/avg_missing.pt"
  check train-average-garbage 1 "$BIN" train average "$TMP/garbage.json" "$M/seam.pt" -o "$TMP/avg_garbage.pt"
  expect_output train-average-garbage "neither a seam model"
  check train-average-one 114 "$BIN" train average "$M/seam.pt" -o "$TMP/avg_one.pt"
  check predict-max-partners 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred2.json" --max-partners 1 -j 1
  check predict-no-displace-copies 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred3.json" --no-displace-copies -j 1
  # No identical panels in this pattern: --no-ring changes nothing.
  predict_unchanged predict-no-ring --no-ring "without identical panels"
  predict_unchanged predict-no-ring-partners --no-ring-partners "without a ring"
  predict_unchanged predict-no-group-candidates --no-group-candidates "without identical panels"
  check predict-no-junction-directions 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_njd.json" \
    --no-junction-directions -j 1
  check predict-no-uncross 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_nu.json" --no-uncross -j 1
  check predict-collar-edge-off 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_ce.json" \
    --collar-edge-probability 0 -j 1
  check predict-collar-edge-bad 105 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_ceb.json" \
    --collar-edge-probability 2 -j 1
  expect_absent predict-collar-edge-bad "$TMP/pred_ceb.json"
  predict_unchanged predict-no-raise-tubes --no-raise-tubes "without identical panels"
  predict_unchanged predict-no-collar-lengths --no-collar-lengths "without collars"
  predict_unchanged predict-no-collar-exchange --no-collar-exchange "without collars"
  predict_unchanged predict-no-collar-ungather --no-collar-ungather "without collars"
  predict_unchanged predict-no-alike-centres --no-alike-centres "without alike collar or bodice halves"
  predict_unchanged predict-no-chained-tubes --no-chained-tubes "without copies of copies"
  predict_unchanged predict-no-insert-unsewn --no-insert-unsewn "without unsewn panels"
  predict_unchanged predict-no-cut-slots --no-cut-slots "without identical panels"
  # A four-panel skirt: the networks sew its front to its back like a two-panel skirt and leave
  # the narrow side panels unsewn; they are let into the two side seams (reconstruct/insert.h).
  check predict-skirt4 0 "$BIN" predict "$DATA/skirts/skirt4_2021.json" -o "$TMP/skirt4.json" -j 1
  expect_output predict-skirt4 "4 seams"
  check predict-skirt4-no-insert 0 "$BIN" predict "$DATA/skirts/skirt4_2021.json" -o "$TMP/skirt4_off.json" -j 1 --no-insert-unsewn
  expect_output predict-skirt4-no-insert "2 seams"
  # Five gathered levels under skirt_dart (convert-levels above): the maps sew their tops and hems
  # to the wrong levels; stack_tiers sews each top to the hem just shorter (reconstruct/tiers.h).
  check predict-levels 0 "$BIN" predict "$TMP/levels.json" -o "$TMP/levels_pred.json" -j 1
  expect_output predict-levels "13 panels, 83 candidate pairs, 24 seams"
  check predict-levels-no-stack 0 "$BIN" predict "$TMP/levels.json" -o "$TMP/levels_off.json" -j 1 --no-stack-tiers
  expect_output predict-levels-no-stack "23 seams"
  predict_unchanged predict-no-stack-tiers --no-stack-tiers "without tiers"
  # skirt_dart has no halves sharing a stretch, no seam end round a sharp corner and no vertex pair to
  # align.
  predict_unchanged predict-share-junctions --share-junctions "with halves sharing a stretch"
  predict_unchanged predict-no-sharp-corners --no-sharp-corners "without seam ends round sharp corners"
  predict_unchanged predict-no-align-vertices --no-align-vertices "without vertices to align"
  check predict-no-short-edges 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_nse.json" --no-short-edges -j 1
  [ -s "$TMP/pred_nse.json" ] && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL predict-no-short-edges: no output"; }
  check predict-no-canonical-starts 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_ncs.json" \
    --no-canonical-starts -j 1
  check predict-no-twin-candidates 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_ntc.json" \
    --no-twin-candidates -j 1
  [ -s "$TMP/pred_ntc.json" ] && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL predict-no-twin-candidates: no output"; }
  check predict-no-sides-apart 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_nsa.json" \
    --no-sides-apart -j 1
  [ -s "$TMP/pred_nsa.json" ] && pass=$((pass + 1)) \
    || { fail=$((fail + 1)); echo "FAIL predict-no-sides-apart: no output"; }
  check predict-rescale-list 0 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_rs.json" --rescale 1.5,0.7 -j 1
  check predict-rescale-bad 105 "$BIN" predict "$DATA/raster/skirt_dart.json" -o "$TMP/pred_rsb.json" --rescale 1.3,0 -j 1
  expect_absent predict-rescale-bad "$TMP/pred_rsb.json"
  check predict-bad 1 "$BIN" predict "$TMP/bad.json" -o "$TMP/pbad.json" --svg "$TMP/pbad.svg"
  expect_output predict-bad "bad.json"
  expect_absent predict-bad "$TMP/pbad.json"
  expect_absent predict-bad-svg "$TMP/pbad.svg"
  check predict-no-models 1 "$BIN" predict "$DATA/gc/two_panels.json" -o "$TMP/pnm.json" --models "$TMP/nomodels"
  expect_output predict-no-models "topology.pt"
  expect_absent predict-no-models "$TMP/pnm.json"
  check predict-batch 0 "$BIN" predict "$DATA/gc" -o "$TMP/batch" --svg -j 2 -q
  [ "$(ls "$TMP"/batch/*_stitched.json 2>/dev/null | wc -l)" -eq 2 ] && [ "$(ls "$TMP"/batch/*_stitched.svg 2>/dev/null | wc -l)" -eq 2 ] \
    && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL predict-batch: expected 2 JSON + 2 SVG"; }
  # The README's quick start: the example skirt comes out whole — dart, both side seams, the
  # waistband's ends, and the one-piece band shared between the front's and the back's waist
  # (TwinOptions::split_shared), with the SVG drawn.
  EXAMPLE="$DATA/../../examples/skirt.json"
  check predict-example 0 "$BIN" predict "$EXAMPLE" -o "$TMP/example.json" --svg "$TMP/example.svg"
  expect_output predict-example "3 panels, 6 candidate pairs, 7 seams"
  [ -s "$TMP/example.svg" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL predict-example: no SVG"; }
  check info-example 0 "$BIN" info "$TMP/example.json"
  expect_output info-example "front [0.00 +32.00 cm] <-> wb"
  expect_output info-example "back [91.02 +14.00 cm] <-> wb"
  expect_output info-example "back [129.35 +14.00 cm] <-> wb"
  # Without the shares the front takes the whole band and the back's waist stays unsewn.
  check predict-example-no-shares 0 "$BIN" predict "$EXAMPLE" -o "$TMP/example_ns.json" --no-twin-shares
  expect_output predict-example-no-shares "3 panels, 6 candidate pairs, 5 seams"
  # Every real DXF-AAMA/ASTM export of the shared data gets stitches and a picture (skipped without it).
  SHARED_DXF="$DATA/../../../shared/data/dxf"
  if [ -d "$SHARED_DXF" ]; then
    n_dxf=$(ls "$SHARED_DXF" | grep -ci '\.dxf$')
    check predict-dxf 0 "$BIN" predict "$SHARED_DXF" -o "$TMP/dxf" --svg -j 2 -q
    expect_output predict-dxf "$n_dxf of $n_dxf patterns predicted"
    [ "$(ls "$TMP"/dxf/*_stitched.svg | wc -l)" -eq "$n_dxf" ] && pass=$((pass + 1)) \
      || { fail=$((fail + 1)); echo "FAIL predict-dxf: not every DXF got a picture"; }
    # The racer-back tank top: its halves look like nothing GarmentCode has and come out unsewn, so
    # its two pieces are read whole, and mirror completion gives both side seams and both straps.
    # (With the session-17 seam model under the session-23 stage 1 the straps stayed unsewn, 2 seams;
    # docs/RESULTS.md "Session 24".)
    check predict-tank 0 "$BIN" predict "$SHARED_DXF/WM SLIM TANK.DXF" -o "$TMP/tank.json" -j 1
    expect_output predict-tank " 4 seams"
  fi
  # Trousers of the 2021 dialect drawn as seen from outside: the two backs are shown to the networks
  # mirrored, as GarmentCode draws them, and come out labelled as backs (skipped without the data).
  SHARED_PANTS="$DATA/../../../shared/data/pattern-2021/pants_straight_sides.json"
  if [ -f "$SHARED_PANTS" ]; then
    check predict-convention 0 "$BIN" predict "$SHARED_PANTS" -o "$TMP/pants.json" -j 1
    expect_output predict-convention "2 pieces seen mirrored"
    grep -A1 '"Lback"' "$TMP/pants.json" | grep -q '"label": "pants_[lr]b"' && pass=$((pass + 1)) \
      || { fail=$((fail + 1)); echo "FAIL predict-convention: Lback not labelled a back trouser piece"; }
    check predict-no-convention 0 "$BIN" predict "$SHARED_PANTS" -o "$TMP/pants_nc.json" --no-convention -j 1
    grep -q "seen mirrored" "$TMP/out" && { fail=$((fail + 1)); echo "FAIL predict-no-convention: still redrawn"; } \
      || pass=$((pass + 1))
  fi
  check predict-as-read 0 "$BIN" predict "$DATA/dxf/entities_english.dxf" -o "$TMP/asread.json" --orientation as-read -j 1
  check predict-bad-orientation 105 "$BIN" predict "$DATA/dxf/entities_english.dxf" -o "$TMP/badorient.json" --orientation sideways
  expect_output predict-bad-orientation "sideways"
  expect_absent predict-bad-orientation "$TMP/badorient.json"
  check predict-batch-svg-path 1 "$BIN" predict "$DATA/gc" -o "$TMP/batch2" --svg "$TMP/x.svg"
  expect_absent predict-batch-svg-path "$TMP/batch2"
fi
# No temporary files left next to outputs.
leftovers=$(find "$TMP" -name '.*.tmp*' | wc -l)
[ "$leftovers" -eq 0 ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL temporaries left: $leftovers"; }

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
