#!/usr/bin/env bash
# Checks that every C++ source of the tree is formatted by clang-format with the root's
# .clang-format (Debian 12's clang-format 14). Exit 1 with the offending files when one is not;
# `deploy/check-format.sh --fix` formats them in place.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
clang_format=${CLANG_FORMAT:-clang-format}
command -v "$clang_format" >/dev/null || { echo "check-format: no $clang_format (deploy/install-deps.sh installs it)" >&2; exit 2; }
mapfile -t files < <(find bench client engine fuzz server tests -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) \
                      -not -path '*/node_modules/*' | sort)
if [[ "${1:-}" == "--fix" ]]; then
  "$clang_format" -i "${files[@]}"
  exit 0
fi
# One run over all files: each unformatted file gets "FILE:LINE:COL: error: code should be
# clang-formatted" lines on stderr.
mapfile -t bad < <("$clang_format" --dry-run --Werror "${files[@]}" 2>&1 >/dev/null |
                   sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: .*/\1/p' | sort -u)
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files are not clang-formatted (run deploy/check-format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files formatted"
