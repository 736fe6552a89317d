#!/bin/sh
# Fetch the real-image test data for tests/detect (and anyone else who wants real faces) from
# Debian 12 packages, without installing them: `apt-get download` + `dpkg -x` into a temp dir,
# then copy only the files the tests read into DEST (default tests/data/external, git-ignored).
#
#   libdlib19.1  examples/faces: photos + 68-point iBUG annotations (testing_/training_with_face_landmarks.xml)
#   kphotoalbum  demo/movie.avi (a person talking to a webcam, 160x120) and five photos without people
#
# Idempotent: files already in DEST are left alone, and nothing is downloaded if all are there.
# Needs apt-get (run as root on a fresh machine, after `apt-get update`).
set -eu

here=$(cd "$(dirname "$0")" && pwd)
dest=${1:-"$here/../tests/data/external"}
mkdir -p "$dest"
dest=$(cd "$dest" && pwd)

dlib_files="testing_with_face_landmarks.xml training_with_face_landmarks.xml
2007_007763.jpg 2008_001009.jpg 2008_001322.jpg 2008_002079.jpg 2008_002470.jpg 2008_002506.jpg
2008_004176.jpg 2008_007676.jpg 2009_004587.jpg"
kpa_files="movie.avi grand_canyon_3.jpg sunset.jpg snow.jpg skagen.jpg skagen_2.jpg"

missing() {  # missing <subdir> <files...>: succeed if any file is absent
  sub=$1; shift
  for f in "$@"; do [ -f "$dest/$sub/$f" ] || return 0; done
  return 1
}

need_dlib=no; need_kpa=no
# shellcheck disable=SC2086
missing dlib_faces $dlib_files && need_dlib=yes
# shellcheck disable=SC2086
missing kphotoalbum $kpa_files && need_kpa=yes
if [ $need_dlib = no ] && [ $need_kpa = no ]; then
  echo "fetch-test-data: everything already in $dest"
  exit 0
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# apt's sandbox user must be able to write the download directory.
chmod 0777 "$tmp"

fetch() {  # fetch <package> <path inside the package> <subdir> <files...>
  pkg=$1; src=$2; sub=$3; shift 3
  echo "fetch-test-data: apt-get download $pkg"
  if ! (cd "$tmp" && apt-get download "$pkg" >/dev/null); then
    echo "fetch-test-data: apt-get download $pkg failed (run apt-get update first?)" >&2
    exit 1
  fi
  deb=$(ls "$tmp"/"${pkg}"_*.deb)
  echo "fetch-test-data: extracting $(basename "$deb") (not installing it)"
  mkdir -p "$tmp/x-$pkg"
  dpkg -x "$deb" "$tmp/x-$pkg"
  mkdir -p "$dest/$sub"
  for f in "$@"; do
    if [ -f "$dest/$sub/$f" ]; then
      echo "  kept    $sub/$f"
    else
      cp "$tmp/x-$pkg/$src/$f" "$dest/$sub/$f"
      echo "  copied  $sub/$f"
    fi
  done
  cp "$tmp/x-$pkg/usr/share/doc/$pkg/copyright" "$dest/$sub/COPYRIGHT.debian"
}

# shellcheck disable=SC2086
[ $need_dlib = yes ] && fetch libdlib19.1 usr/share/doc/libdlib19.1/examples/faces dlib_faces $dlib_files
# shellcheck disable=SC2086
[ $need_kpa = yes ] && fetch kphotoalbum usr/share/kphotoalbum/demo kphotoalbum $kpa_files
echo "fetch-test-data: done, data in $dest"
