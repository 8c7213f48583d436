#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# check_format.sh TOP: every tracked C source and header is as the tree's .clang-format writes it
# (the fuzz corpora and crafted fixtures are data). Skips (77) without clang-format or git.
top=$1
command -v clang-format >/dev/null 2>&1 || { echo "skipped: no clang-format (tools/setup.sh installs it)"; exit 77; }
git -C "$top" rev-parse --git-dir >/dev/null 2>&1 || { echo "skipped: $top is not a git work tree"; exit 77; }
cd "$top" || exit 1
files=$(git ls-files '*.c' '*.h' | grep -v '^tests/drumsim/corpus/' | grep -v '^tests/drumsim/fixtures/')
# shellcheck disable=SC2086
if ! clang-format --dry-run --Werror $files; then
  echo "FAIL: the files above differ from .clang-format's layout (clang-format -i FILE mends them)"
  exit 1
fi
echo "check_format: $(printf '%s\n' $files | wc -l) files as .clang-format writes them"
