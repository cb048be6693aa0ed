#!/usr/bin/env bash
# Evaluation sets of constructions the corpus lacks, from the validation patterns of one corpus:
#   scripts/style_sets.sh godets|godet-skirt|tiers|levels CORPUS_DIR OUT_DIR [SPLIT_FILE]
# Every val pattern of the split found in CORPUS_DIR (as <id>_specification.json) is written by
# `seamnet convert --godets` (or `--godet-skirt`, `--tiers`, `--levels`) with seed = its position among those found (1, 2, …);
# patterns to which nothing was added (no skirt, or a slit beside a hem) are left out. Score the
# result with `seamnet eval stitches --data OUT_DIR --models models --anonymise 1`.
set -euo pipefail
style=${1:?usage: style_sets.sh godets|godet-skirt|tiers|levels CORPUS_DIR OUT_DIR [SPLIT_FILE]}
corpus=${2:?corpus folder}
out=${3:?output folder}
here=$(cd "$(dirname "$0")/.." && pwd)
split=${4:-$here/splits/split.json}
bin=${SEAMNET:-$here/build/seamnet}
case "$style" in godets|godet-skirt|tiers|levels) ;; *) echo "style_sets.sh: style must be godets, godet-skirt, tiers or levels, not '$style'" >&2; exit 2;; esac
mkdir -p "$out"
# The ids of the split's "val" list, one per line (the file writes one id per line).
ids=$(sed -n '/"val": *\[/,/\]/p' "$split" | grep -o '"[^"]*"' | tr -d '"' | grep -v '^val$')
n=0 kept=0
for id in $ids; do
  f="$corpus/${id}_specification.json"
  [ -f "$f" ] || continue
  n=$((n + 1))
  msg=$("$bin" convert "$f" -o "$out/${id}_specification.json" "--$style" --seed "$n")
  case "$msg" in
    *"(0 godet inserts added)"*|*"(0 tier pieces added)"*) rm -f "$out/${id}_specification.json" ;;
    *) kept=$((kept + 1)) ;;
  esac
done
echo "$out: $kept of $n val patterns with $style"
