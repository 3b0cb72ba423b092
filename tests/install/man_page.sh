#!/usr/bin/env bash
# install.man_page: the installed vehsim.1 renders without warnings, `man` finds
# it in the install tree, and it is in step with `vehsim --help` (every option
# and environment variable, and the version).
. "$(dirname "$0")/common.sh"
page=$P/share/man/man1/vehsim.1
command -v groff >/dev/null || { echo "SKIP: no groff (apt-get install groff-base)"; exit 77; }
w=$(groff -man -Tutf8 -ww -z "$page" 2>&1)
check "groff -man -ww: no warnings" [ -z "$w" ]
[ -z "$w" ] || echo "$w" >&2
if command -v man >/dev/null; then
  w=$(MANWIDTH=80 man --warnings -l "$page" 2>&1 >/dev/null)
  check "man --warnings -l: no warnings" [ -z "$w" ]
  [ -z "$w" ] || echo "$w" >&2
  check "man -M finds it in the install" [ "$(man -M "$P/share/man" -w vehsim 2>/dev/null)" = "$page" ]
fi
text=$(MANWIDTH=200 man -l "$page" 2>/dev/null || groff -man -Tutf8 "$page" 2>/dev/null)
help=$("$P/bin/vehsim" --help)
for opt in $(grep -oE '^  (-[A-Za-z-]+)(, --[a-z]+)?' <<<"$help" | tr -d ','); do
  check "the man page has option $opt" grep -qE -- "(^|[ ,])$opt( |,|$)" <<<"$text"
done
for var in $(grep -oE 'VEHSIM_[A-Z_]+' <<<"$help" | sort -u); do
  check "the man page has $var" grep -q "$var" <<<"$text"
done
version=$("$P/bin/vehsim" --version | awk '{ print $2 }')
check "the man page is for vehsim $version" grep -q "^\.TH VEHSIM 1 .*\"vehsim $version\"" "$page"
finish
