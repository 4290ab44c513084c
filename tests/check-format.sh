#!/bin/sh
# The sources follow .clang-format (CODING_STYLE.md).  clang-format is a
# developer's tool, not a build dependency: without it (or with another
# major version than Debian 12's 14, whose output may differ) the test is
# skipped (77) rather than failed.
root=$1
command -v clang-format >/dev/null 2>&1 || { echo "clang-format not installed: skipped"; exit 77; }
clang-format --version | grep -q 'version 14\.' || { echo "clang-format is not version 14: skipped"; exit 77; }
cd "$root" || exit 1
clang-format --dry-run -Werror src/*/*.c src/*/*.h tests/*.c tests/*.h tests/fuzz/*.c
