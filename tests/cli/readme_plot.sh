# SPDX-License-Identifier: GPL-3.0-or-later
# The README's commands of "Comparing runs" run as written (with this
# build's executable and the repository's paths) and write the pictures
# they name (the runs shortened to 2000 steps); the gallery's script draws
# its four pictures (--quick).
# usage: bash readme_plot.sh PATH_TO_cellclutch SOURCE_DIR
source "$(dirname "$0")/common.bash"
cd "$TMP" || exit 1
set -o pipefail
sed -n '/^\*\*Comparing runs/,/^\*\*Figure options/p' "$SRC/README.md" >section.md
awk '/^```sh$/ {on = 1; next} /^```$/ {on = 0} on' section.md >blocks.sh
[ "$(grep -c 'cellclutch' blocks.sh)" -ge 4 ] || fail "the README's comparison commands were not found"
sed -e "s|\./build/cellclutch|\"$EXE\"|g" -e "s|docs/gallery/|$SRC/docs/gallery/|g" \
    -e "s| models/| $SRC/models/|g" \
    -e "s|--quiet|--quiet --set run.steps=2000|" blocks.sh >run.sh
bash -e run.sh >out.txt 2>err.txt || { cat err.txt >&2; fail "the README's comparison commands"; }
for picture in cil-com.png cil-polarity-p2.png ablate-com.png; do
    grep -xF "wrote $picture" out.txt >/dev/null || fail "no 'wrote $picture': $(cat out.txt)"
    [ -s "$picture" ] || fail "$picture was not written"
done

mkdir gallery
bash "$SRC/docs/gallery/make_gallery.sh" "$(dirname "$EXE")" gallery --quick >gallery.txt 2>&1 ||
    { cat gallery.txt >&2; fail "make_gallery.sh"; }
for picture in cil-com cil-tension-profile traction cil-speed-small; do
    [ -s "gallery/$picture.png" ] || fail "the gallery lacks $picture.png"
done
# every picture the README shows is one the script draws
grep -o 'docs/gallery/[a-z-]*\.png' "$SRC/README.md" | sort -u >shown.txt
while read -r shown; do
    [ -s "gallery/$(basename "$shown")" ] || fail "README shows $shown, which make_gallery.sh does not draw"
    [ -s "$SRC/$shown" ] || fail "README shows $shown, which is not in the repository"
done <shown.txt
echo "readme plot: OK"
