#!/usr/bin/env bash
# Lint: every C++ file git tracks is formatted as .clang-format says (the way Drake's
# add_lint_tests() checks its tree). Prints each file that differs and the command that fixes it.
# Usage: test_format.sh SOURCE_DIR
set -u
root=${1:?usage: test_format.sh SOURCE_DIR}
cd "$root" || exit 2
command -v clang-format >/dev/null || { echo "clang-format not installed (tools/setup/install-deps.sh installs it)"; exit 2; }
[ -f .clang-format ] || { echo "no .clang-format in $root"; exit 2; }
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' '*.h' '*.cc')
else  # an exported tree without .git
    mapfile -t files < <(find libs processes sim tools tests -name '*.cpp' -o -name '*.hpp' -o -name '*.h' | sort)
fi
[ ${#files[@]} -gt 50 ] || { echo "found only ${#files[@]} C++ files under $root"; exit 2; }
# One clang-format call for the whole tree; its diagnostics name the files that differ.
mapfile -t bad < <(clang-format --dry-run -Werror "${files[@]}" 2>&1 |
    sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
    printf 'not formatted: %s\n' "${bad[@]}"
    echo "fix: clang-format -i ${bad[*]}"
    exit 1
fi
echo "${#files[@]} C++ files formatted as .clang-format says"
