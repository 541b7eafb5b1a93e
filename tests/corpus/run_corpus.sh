#!/usr/bin/env bash
# The corpus test: every .slf under ../shared/slide_corpus is checked (--check) and
# rendered headless with no X server (Tk stand-ins), each with a time limit. A scene
# may have errors (exit 1: the scene is wrong or uses what slideview lacks), but
# slideview must never crash, hang, or exit with a usage error. Writes a TSV report
# (scene, check status, errors, warnings, render status) to $2 for
# docs/compatibility.md (scripts/corpus-report).
#   run_corpus.sh SLIDEVIEW REPORT.tsv CORPUS_DIR
set -u
bin=$1 report=$2 corpus=$3
if [ ! -d "$corpus" ]; then
  echo "corpus not found at $corpus"
  exit 1
fi
tmp=$(mktemp -d)
# Scenes that may render blank (tests/corpus/draws_nothing.txt, with the reasons).
allowed_blank=$(sed -n 's/^\([^# ][^ ]*\).*/\1/p' "$(dirname "$0")/draws_nothing.txt")
trap 'rm -rf "$tmp"' EXIT
fail=0 n=0
printf 'scene\tcheck\terrors\twarnings\trender\n' > "$report"
while IFS= read -r f; do
  n=$((n + 1))
  rel=${f#"$corpus"/}
  timeout 60 env -u DISPLAY "$bin" --check "$f" > "$tmp/out" 2>&1
  c=$?
  errors=$(grep -c ': error:' "$tmp/out")
  warnings=$(grep -c ': warning:' "$tmp/out")
  timeout 120 env -u DISPLAY "$bin" --headless --size 320x240 -o "$tmp/shot.png" "$f" > "$tmp/rout" 2>&1
  r=$?
  printf '%s\t%s\t%s\t%s\t%s\n' "$rel" "$c" "$errors" "$warnings" "$r" >> "$report"
  for code in $c $r; do
    if [ "$code" -ne 0 ] && [ "$code" -ne 1 ]; then
      echo "FAIL: $rel: exit status $code ($( [ "$code" -eq 124 ] && echo timeout || echo crash or usage error))"
      tail -5 "$tmp/out" "$tmp/rout"
      fail=1
    fi
  done
  if [ "$r" -eq 0 ] && [ ! -s "$tmp/shot.png" ]; then
    echo "FAIL: $rel: exit 0 but no screenshot"
    fail=1
  fi
  # A render of one colour drew nothing: a scene that drew geometry must go on drawing.
  if [ -s "$tmp/shot.png" ] && command -v identify > /dev/null; then
    colours=$(identify -format %k "$tmp/shot.png" 2> /dev/null || echo 0)
    if [ "$colours" -le 1 ] && ! grep -qxF "$rel" <<< "$allowed_blank"; then
      echo "FAIL: $rel: the headless render is blank (one colour): it draws nothing"
      fail=1
    fi
  fi
  rm -f "$tmp/shot.png"
done < <(find "$corpus" -name '*.slf' | sort)
clean=$(awk -F'\t' 'NR > 1 && $2 == 0' "$report" | wc -l)
echo "corpus: $n scenes, $clean load without errors; report in $report"
exit $fail
