#!/usr/bin/env bash
# Formats every C and C++ file git tracks with the repository's .clang-format (Google style, 120 columns).
#   scripts/format.sh           rewrite the files in place
#   scripts/format.sh --check   change nothing; list the files that are not formatted and exit 1 if any
#   scripts/format.sh --help    this text
# Needs clang-format (Debian's clang-format package, which scripts/install-deps.sh installs).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=fix
case "${1:-}" in
  "") ;;
  --check) mode=check ;;
  -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "format.sh: unknown option '$1' (expected --check or --help)" >&2; exit 2 ;;
esac
if ! command -v clang-format >/dev/null; then
  echo "format.sh: clang-format not found: run scripts/install-deps.sh (Debian package clang-format)" >&2
  exit 2
fi
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "format.sh: $(pwd) is not a git checkout (the files to format are the ones git tracks)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files -- '*.c' '*.h' '*.cpp' '*.hpp')
if ((${#files[@]} == 0)); then echo "format.sh: git lists no C or C++ file" >&2; exit 2; fi
if [[ $mode == fix ]]; then
  clang-format -i -- "${files[@]}"
  echo "format.sh: formatted ${#files[@]} files"
  exit 0
fi
# One clang-format run over every file: it names each file that differs from its formatted form.
report=$(clang-format --dry-run --Werror -- "${files[@]}" 2>&1) && status=0 || status=$?
if ((status != 0)); then
  mapfile -t unformatted < <(grep -oE '^[^:]+:[0-9]+:[0-9]+: error' <<<"$report" | cut -d: -f1 | sort -u)
  if ((${#unformatted[@]} == 0)); then
    echo "format.sh: clang-format failed: $report" >&2
    exit 2
  fi
  printf 'format.sh: not formatted (run scripts/format.sh): %s\n' "${unformatted[@]}" >&2
  echo "format.sh: ${#unformatted[@]} of ${#files[@]} files need formatting" >&2
  exit 1
fi
echo "format.sh: all ${#files[@]} files formatted"
