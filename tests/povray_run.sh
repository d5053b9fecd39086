#!/bin/sh
# tests/povray_run.sh DIR ARG... - runs `povray ARG...` in DIR as the tests do (no display, no
# messages, no gamma correction, no quality shortcuts; its output in DIR/povray.log).
#
# Where RT_POVRAY_CACHE names a folder, the files a run writes are kept there under a digest of
# POV-Ray's version, the arguments and every file in DIR, and a later run with the same digest
# gets copies of them instead of a render: the seven test configurations and repeated runs of
# make test ask for the very same reference images.
set -u
dir=$1; shift
render() { (cd "$dir" && povray "$@" -D -V -GA -UA +Q9 > povray.log 2>&1); }
[ -n "${RT_POVRAY_CACHE:-}" ] || { render "$@"; exit; }

listing() { (cd "$dir" && for f in *; do [ -f "$f" ] && printf '%s\n' "$f"; done | LC_ALL=C sort); }
key=$({ povray --version 2>&1 | head -n 1; printf '%s\n' "$@"
        listing | while IFS= read -r f; do printf '%s %s\n' "$f" "$(wc -c < "$dir/$f")"; cat "$dir/$f"; done
      } | sha256sum | cut -c1-40)
entry=$RT_POVRAY_CACHE/$key
if [ -d "$entry" ]; then cp "$entry"/* "$dir"/ && exit 0; fi

mkdir -p "$RT_POVRAY_CACHE" || { render "$@"; exit; }
new=$(mktemp -d "$RT_POVRAY_CACHE/.new.XXXXXX") || { render "$@"; exit; }
touch "$new/.start"
render "$@" || { rc=$?; rm -rf "$new"; exit $rc; }
# what the run wrote, new files and overwritten ones alike
(cd "$dir" && find . -maxdepth 1 -type f -newer "$new/.start") | while IFS= read -r f; do cp "$dir/$f" "$new/"; done
rm -f "$new/.start"
# another run may have stored the same entry meanwhile: theirs is as good
mv "$new" "$entry" 2>/dev/null || rm -rf "$new"
exit 0
