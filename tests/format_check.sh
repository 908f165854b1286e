#!/bin/sh
# Every C++ file of the repository follows .clang-format (clang-format 14,
# Debian's clang-format). Prints the files that do not, and fails.
# Usage: tests/format_check.sh CLANG_FORMAT SOURCE_DIR
set -eu
clang_format=$1
cd "$2"
bad=0
for f in $(find bonds src tests -name '*.cpp' -o -name '*.hpp' | grep -v node_modules | sort); do
    if ! "$clang_format" --dry-run --Werror "$f" > /dev/null 2>&1; then
        echo "not formatted: $f (clang-format -i $f)"
        bad=1
    fi
done
exit $bad
