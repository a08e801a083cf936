#!/usr/bin/env bash
# The project speaks of itself only: no tracked text file names the
# working periods it was written in, numbers of the project's tracker or
# absolute paths of the machine it was written on (dates, commits and
# repository-relative paths instead).  Upstream issues are cited by their addresses
# (https://github.com/.../issues/N), which this does not match.
# Usage: workplace_words_test.sh SOURCE_DIR.  Exit 77 (skipped) outside a
# git checkout.
set -u
cd "$1" || exit 1
git rev-parse --is-inside-work-tree > /dev/null 2>&1 || {
  echo "not a git checkout: skipped"
  exit 77
}
# The patterns are split so that this file does not match itself.
words='\bsess''ions?\b|\biss''ue #?[0-9]+'
paths='/wo''rk/|/t''mp/tmp\.'
hits=$(git grep -I -n -i -E "$words|$paths" -- . ':!*.csv' ':!*.json' \
  ':!tests/fuzz/corpus' | head -20)
if [ -n "$hits" ]; then
  echo "tracked files that speak of the workplace:"
  echo "$hits"
  exit 1
fi
echo "no workplace words in $(git ls-files | wc -l) tracked files"
