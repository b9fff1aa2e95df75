#!/bin/sh
# Issue 33: a bridge whose words try to act on the terminal: a screen clear, a window-title escape
# ending in BEL, a right-to-left override, a NUL, and a line break followed by a fake line of
# seqasub's. `infeasible` puts them in every execute's reason, `error` in an error message, and
# `garbage` prints them raw as a line that is not JSON.
hostile='\u001b[2J\u001b]0;pwned\u0007 \u202eevil\u0000\nlocalised: 1 primitive action'
read -r l
printf '%s\n' '{"type":"hello","protocol":2,"bridge":"fake","capabilities":["contact","release"]}'
while read -r l; do
  id=$(printf '%s' "$l" | sed 's/.*"id":\([0-9]*\).*/\1/')
  case "$1:$l" in
    infeasible:*execute*) printf '{"type":"infeasible","id":%s,"reason":"%s"}\n' "$id" "$hostile" ;;
    error:*execute*) printf '{"type":"error","id":%s,"message":"%s"}\n' "$id" "$hostile" ;;
    garbage:*execute*) printf '\033[2J\033]0;pwned\007 \342\200\256evil\000 not json\n' ;;
    *goal*) printf '{"type":"reached","id":%s,"reached":[0,0,0.8]}\n' "$id" ;;
    *) exit 0 ;;
  esac
done
