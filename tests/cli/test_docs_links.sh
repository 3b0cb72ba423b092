#!/usr/bin/env bash
# The user guide's links and cited files resolve inside the repository, and no
# page cites the internal specification (docs/check_links.lua), plus a check that
# the checker itself fails on a broken link, a missing file and a spec citation.
# Usage: test_docs_links.sh PATH/TO/vehsim
set -u
VEHSIM=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$(dirname "$0")/checks.sh"   # check (passed, failed)

out=$("$VEHSIM" "$root/docs/check_links.lua" "$root" 2>&1); rc=$?
check "docs/check_links.lua passes on the repository" [ $rc -eq 0 ]
[ $rc -eq 0 ] || echo "$out" >&2
echo "$out" | tail -2

# the checker can fail: a copy of the guide with one fault of each kind
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/repo"
cp -r "$root/docs" "$root/README.md" "$root/LICENSE" "$tmp/repo/"
for d in src lua tests scripts routes vehicles data bench examples man cmake fuzz; do
  [ -e "$root/$d" ] && ln -s "$root/$d" "$tmp/repo/$d"
done
printf '\nSee [nowhere](no_such_page.md), [a heading](theory/model.md#no-such-heading),\n' >>"$tmp/repo/docs/roads.md"
printf 'src/core/no_such_file.c and MODEL.md.\n' >>"$tmp/repo/docs/roads.md"
out=$("$VEHSIM" "$tmp/repo/docs/check_links.lua" "$tmp/repo" 2>&1); rc=$?
check "a broken guide fails" [ $rc -ne 0 ]
check "  the missing page is named" grep -q "link (no_such_page.md)" <<<"$out"
check "  the missing heading is named" grep -q "no heading #no-such-heading" <<<"$out"
check "  the missing cited file is named" grep -q "cites src/core/no_such_file.c" <<<"$out"
check "  the spec citation is named" grep -q "docs/roads.md cites MODEL.md" <<<"$out"
check "  exactly those four" grep -q "^.* passed, 4 failed$" <<<"$out"

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
