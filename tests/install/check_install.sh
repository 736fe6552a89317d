#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, moved elsewhere afterwards, then the installed
# programs run with the source and build trees made unreachable (a private mount namespace
# with empty tmpfs over both): `facecloner --help`, `mesh info` and `rig init` on an installed
# built-in avatar, and the installed studio under the test's X display, whose screen must
# show the avatar. strace also records every path the CLI opens: none may be in either tree.
# The desktop entry and AppStream metainfo must validate, and every shipped asset folder
# must carry its SOURCE.md.
#   check_install.sh <build dir> <source dir> [<fc_screen_grab>]
set -uo pipefail
build=$(realpath "$1") src=$(realpath "$2") grab=${3:-}
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
need() { command -v "$1" >/dev/null || { echo "check_install.sh: '$1' is missing (scripts/setup.sh installs $2)"; exit 1; }; }
need desktop-file-validate desktop-file-utils
need appstreamcli appstream
need strace strace
need groff groff-base
need xvfb-run xvfb

tmp=$(mktemp -d /tmp/fc-install-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
case "$tmp/" in "$src"/* | "$build"/*) echo "check_install.sh: $tmp is inside the trees it hides"; exit 1 ;; esac

# --- install, then move: nothing may depend on the prefix it was installed to ---------------
cmake --install "$build" --prefix "$tmp/stage/usr" > "$tmp/install.log" || { cat "$tmp/install.log"; exit 1; }
mkdir -p "$tmp/moved"
mv "$tmp/stage/usr" "$tmp/moved/usr"
p="$tmp/moved/usr"
echo "installed $(wc -l < "$tmp/install.log") files, moved to $p"

# --- what is installed where ---------------------------------------------------------------
for f in bin/facecloner share/facecloner/avatars/astronaut_face/astronaut_face.obj \
         share/facecloner/detect/blazeface_front_128.onnx share/doc/facecloner/README.md \
         share/doc/facecloner/LICENSE share/doc/facecloner/copyright share/man/man1/facecloner.1 \
         share/bash-completion/completions/facecloner; do
  [ -s "$p/$f" ] || fail "$f not installed"
done
for d in "$p"/share/facecloner/avatars/*/ "$p"/share/facecloner/detect/; do
  [ -s "$d/SOURCE.md" ] || fail "${d#"$p"/} ships without its SOURCE.md"
done
for f in "$p"/bin/*; do
  rpath=$(readelf -d "$f" | grep -E 'R(UN)?PATH' || true)
  case "$rpath" in *"$src"* | *"$build"*) fail "$(basename "$f") keeps a run path into the trees: $rpath" ;; esac
done
# The man page has a section for every command `facecloner --help` lists, and formats cleanly.
for c in $("$p/bin/facecloner" --help | awk '/^commands:/{on=1; next} on && /^$/{exit} on {print $1}'); do
  grep -q "^\.SS \"facecloner ${c//-/\\\\-}\"" "$p/share/man/man1/facecloner.1" || fail "man page has no section for '$c'"
done
for m in "$p"/share/man/man1/*.1; do
  warnings=$(groff -k -man -Tutf8 -ww -z "$m" 2>&1)
  [ -z "$warnings" ] || fail "$(basename "$m"): groff warns: $warnings"
done

if [ -n "$grab" ]; then
  app=org.facecloner.Studio
  for f in bin/facecloner-studio share/applications/$app.desktop share/metainfo/$app.metainfo.xml \
           share/icons/hicolor/scalable/apps/$app.svg share/icons/hicolor/48x48/apps/$app.png \
           share/mime/packages/facecloner.xml share/man/man1/facecloner-studio.1; do
    [ -s "$p/$f" ] || fail "$f not installed"
  done
  desktop-file-validate "$p/share/applications/$app.desktop" || fail "desktop-file-validate"
  appstreamcli validate --no-net "$p/share/metainfo/$app.metainfo.xml" > "$tmp/appstream.log" 2>&1 ||
    { cat "$tmp/appstream.log"; fail "appstreamcli validate"; }
  grep -q '^Exec=facecloner-studio ' "$p/share/applications/$app.desktop" || fail "desktop Exec is not the installed studio"
  # Every MIME type the entry claims is known: Debian's database or our package file.
  for t in $(sed -n 's/^MimeType=//p' "$p/share/applications/$app.desktop" | tr ';' ' '); do
    grep -q "type=\"$t\"" "$p/share/mime/packages/facecloner.xml" /usr/share/mime/packages/*.xml ||
      fail "MIME type $t is declared nowhere"
  done
fi

# --- the installed programs with both trees out of reach -----------------------------------
# Copies of what runs inside (this script and the grabber live in the trees being hidden).
cp "$0" "$tmp/check_install.sh"
[ -n "$grab" ] && cp "$grab" "$tmp/fc_screen_grab"
cat > "$tmp/hidden.sh" <<'INNER'
set -uo pipefail
p=$1 tmp=$2 src=$3 build=$4 with_studio=$5 hidden=$6
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
if [ "$hidden" = 1 ]; then
  [ -e "$src/CMakeLists.txt" ] && fail "the source tree is still reachable"
  [ -e "$build/CMakeCache.txt" ] && fail "the build tree is still reachable"
fi
export HOME="$tmp/home" XDG_CONFIG_HOME="$tmp/home/.config" XDG_DATA_HOME="$tmp/home/.local/share"
export XDG_CACHE_HOME="$tmp/home/.cache" XDG_RUNTIME_DIR="$tmp/runtime"
mkdir -p "$HOME" "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
unset FC_RESOURCE_DIR
cd "$tmp"
# LeakSanitizer cannot run under ptrace: a sanitizer build's CLI is traced without it.
trace() { ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" strace -f -qq -e trace=%file -o "$tmp/trace.$1" "${@:2}"; }

trace help "$p/bin/facecloner" --help > help.txt || fail "facecloner --help exits $?"
grep -q "^  rig " help.txt || fail "facecloner --help lists no rig command"
trace mesh "$p/bin/facecloner" mesh info > mesh.txt || fail "facecloner mesh info (the default avatar) exits $?"
grep -q "$p/share/facecloner/avatars/astronaut_face/astronaut_face.obj" mesh.txt ||
  fail "mesh info did not describe the installed default avatar: $(head -3 mesh.txt)"
trace rig "$p/bin/facecloner" rig init "$p/share/facecloner/avatars/astronaut_face/astronaut_face.obj" -o rig.json ||
  fail "facecloner rig init exits $?"
"$p/bin/facecloner" rig info rig.json > rig.txt || fail "facecloner rig info exits $?"
grep -qi "cluster" rig.txt || fail "rig info shows no clusters: $(head -5 rig.txt)"
for t in "$tmp"/trace.*; do
  bad=$(grep -E "\"($src|$build)(/|\")" "$t" | head -3)
  [ -z "$bad" ] || fail "$(basename "$t"): the CLI tried paths in the trees: $bad"
done
echo "CLI: $(grep -c . "$tmp/trace.rig") file calls in rig init, none into the source or build tree"
if [ "$hidden" = 1 ]; then
  # Control: without the installed resources nothing else is found (the compiled-in
  # fallback into the source tree is out of reach), so the runs above used the prefix's.
  mv "$p/share/facecloner" "$p/share/facecloner.away"
  "$p/bin/facecloner" mesh info > /dev/null 2> control.err && fail "mesh info found an avatar without the installed resources"
  mv "$p/share/facecloner.away" "$p/share/facecloner"
fi

if [ "$with_studio" = 1 ]; then
  # The installed studio with its default avatar and no demo: only the avatar is skin-toned.
  # On an X server of its own: ctest runs GUI tests side by side on the shared display, and
  # the grab reads the whole screen.
  cat > "$tmp/studio.sh" <<'STUDIO'
"$1/bin/facecloner-studio" --no-demo > "$2/studio.log" 2>&1 &
studio=$!
trap 'kill "$studio" 2>/dev/null' EXIT
"$2/fc_screen_grab" "$2/studio.png" 0.01 60
grabbed=$?
kill -0 "$studio" 2>/dev/null || { echo "the installed studio exited early: $(tail -5 "$2/studio.log")"; grabbed=1; }
kill "$studio" 2>/dev/null
wait "$studio" 2>/dev/null
exit $grabbed
STUDIO
  xvfb-run -a -s "-screen 0 1280x1024x24" bash "$tmp/studio.sh" "$p" "$tmp" ||
    fail "the installed studio's screen shows no avatar (studio.log: $(tail -3 studio.log))"
fi
exit $fails
INNER

with_studio=0
[ -n "$grab" ] && with_studio=1
if unshare --mount true 2>/dev/null; then
  # Private mounts: empty tmpfs over both trees, seen by this one process tree only.
  unshare --mount bash -c 'mount -t tmpfs fc-hidden "$1" || exit 1; if [ -d "$2/CMakeFiles" ]; then mount -t tmpfs fc-hidden "$2" || exit 1; fi; shift 2; exec bash "$@"' \
    _ "$src" "$build" "$tmp/hidden.sh" "$p" "$tmp" "$src" "$build" "$with_studio" 1
  rc=$?
else
  echo "check_install.sh: cannot make a private mount namespace here (not root?): the trees stay visible, strace alone checks the CLI"
  bash "$tmp/hidden.sh" "$p" "$tmp" "$src" "$build" "$with_studio" 0
  rc=$?
fi
fails=$((fails + rc))
if [ -f "$tmp/studio.png" ] && [ -n "${FC_INSTALL_TEST_SCREENSHOT:-}" ]; then cp "$tmp/studio.png" "$FC_INSTALL_TEST_SCREENSHOT"; fi
echo "check_install.sh: $fails failure(s)"
[ $fails -eq 0 ]
