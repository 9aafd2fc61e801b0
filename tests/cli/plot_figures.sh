# SPDX-License-Identifier: GPL-3.0-or-later
# `plot` figures as a reader gets them: several runs and the points of a
# sweep overlaid with one legend entry per curve, labelled by what differs
# (read back from the SVG's <text> elements, which must hold every word
# drawn: no glyph outlines); titles that say what --set changed; PNG pixel
# sizes and the dpi recorded (pHYs, every chunk's CRC checked with zlib) for
# --size and --dpi; the colour bar's caption counting the values beyond
# its range; a kymograph's bars as one image in SVG; the warning line
# under 3 samples; log axes; and the refusals
# (--point on a run's file, a kymograph of a whole sweep, --label counts,
# sizes, a model_sets attribute that is not a string).
# usage: bash plot_figures.sh PATH_TO_cellclutch SOURCE_DIR
source "$(dirname "$0")/common.bash"
cd "$TMP" || exit 1
set -o pipefail
need_h5py

# The texts of an SVG's <text> elements, one a line; fails on a glyph
# outline (cairo's way of drawing text as paths) or a document that does
# not parse.
svg_texts() {
    "$PY" - "$1" <<'PY'
import sys, xml.etree.ElementTree as ET
path = sys.argv[1]
doc = open(path, encoding="utf-8").read()
if "glyph" in doc:
    sys.exit(path + ": text drawn as glyph outlines")
root = ET.fromstring(doc)
ns = "{http://www.w3.org/2000/svg}"
texts = [t.text or "" for t in root.iter(ns + "text")]
if not texts:
    sys.exit(path + ": no <text> elements")
print("\n".join(texts))
PY
}

# A PNG's width, height and dpi (from pHYs), every chunk's CRC checked.
png_info() {
    "$PY" - "$1" <<'PY'
import struct, sys, zlib
b = open(sys.argv[1], "rb").read()
assert b[:8] == b"\x89PNG\r\n\x1a\n", "no PNG signature"
pos, w, h, dpi = 8, None, None, None
while pos < len(b):
    n, = struct.unpack(">I", b[pos:pos + 4])
    kind, data = b[pos + 4:pos + 8], b[pos + 8:pos + 8 + n]
    crc, = struct.unpack(">I", b[pos + 8 + n:pos + 12 + n])
    assert zlib.crc32(kind + data) & 0xffffffff == crc, "bad CRC in " + kind.decode()
    if kind == b"IHDR":
        w, h = struct.unpack(">II", data[:8])
    if kind == b"pHYs":
        x, y, unit = struct.unpack(">IIB", data)
        assert unit == 1 and x == y, "pHYs not square pixels per metre"
        dpi = round(x * 0.0254)
    pos += 12 + n
print(w, h, dpi)
PY
}

# the runs of the issue: the 50-cell cluster with three CIL plugins
for cil in relocate head_stop_only none; do
    run_cc 0 run --set mechanisms.cil.plugin=$cil --set run.steps=2000 --samples 4 \
        -o "$cil.h5" --quiet
done
run_cc 0 run --set run.steps=2000 -o one.h5 --quiet

# --- several files: one legend entry per run, labelled by what differs -------
run_cc 0 plot relocate.h5 head_stop_only.h5 none.h5 --what com -o cmp.svg
svg_texts cmp.svg >cmp.txt || fail "cmp.svg"
for cil in relocate head_stop_only none; do
    [ "$(grep -cxF "mechanisms.cil.plugin=$cil" cmp.txt)" -eq 1 ] ||
        fail "the legend lacks the entry of $cil once: $(cat cmp.txt)"
done
# the --set every run shares is in the title, not in the labels
grep -F "cluster50_random [run.steps=2000]" cmp.txt >/dev/null || fail "title: $(cat cmp.txt)"
grep -F "warning" cmp.txt >/dev/null && fail "4 samples warned of"
# --label replaces them, once per curve
run_cc 0 plot relocate.h5 none.h5 --what speed --label "with CIL" --label "without" -o lab.svg
svg_texts lab.svg >lab.txt
grep -cxF "with CIL" lab.txt >/dev/null && grep -cxF "without" lab.txt >/dev/null ||
    fail "--label: $(cat lab.txt)"
run_cc 2 plot relocate.h5 none.h5 --what com --label one -o x.png
expect_in "$TMP/err" "1 --label for 2 curve(s)"
for kind in traction-profile tension-profile; do
    run_cc 0 plot relocate.h5 head_stop_only.h5 none.h5 --what $kind -o "$kind.svg"
    svg_texts "$kind.svg" >"$kind.txt"
    [ "$(grep -c '^mechanisms.cil.plugin=' "$kind.txt")" -eq 3 ] || fail "$kind legend"
done
run_cc 2 plot relocate.h5 none.h5 --what tension -o x.png
expect_in "$TMP/err" "a kymograph draws one run"

# --- the title says what --set changed -----------------------------------
run_cc 0 plot none.h5 --what tension -o none.svg
svg_texts none.svg >none.txt
grep -F "cluster50_random [run.steps=2000, mechanisms.cil.plugin=none]" none.txt >/dev/null ||
    fail "the title does not say what --set changed: $(head -3 none.txt)"
run_cc 0 plot none.h5 --what tension --title 'Fig. 1 <a & b>' -o t.svg
grep -F 'Fig. 1 &lt;a &amp; b&gt;' t.svg >/dev/null || fail "--title not escaped as XML text"
svg_texts t.svg | grep -xF 'Fig. 1 <a & b>' >/dev/null || fail "--title"
run_cc 0 plot none.h5 --what tension --no-title -o nt.svg
grep -F 'font-weight="bold"' nt.svg >/dev/null && fail "--no-title drew a title"

# --- a sweep: one curve per point, or the point --point -----------------
cat >cil.yaml <<'YAML'
name: cil_ablation
cells: {count: 50, polarity: random}
run: {steps: 2000, samples: 3}
sweep:
  product:
    mechanisms.cil.plugin: [relocate, head_stop_only, none]
YAML
run_cc 0 sweep cil.yaml -o cil.h5 --quiet
run_cc 0 plot cil.h5 --what com -o sweep.svg
svg_texts sweep.svg >sweep.txt
for cil in relocate head_stop_only none; do
    [ "$(grep -cxF "mechanisms.cil.plugin=$cil" sweep.txt)" -eq 1 ] ||
        fail "the sweep's legend lacks $cil once: $(cat sweep.txt)"
done
run_cc 0 plot cil.h5 --what com
expect_in "$TMP/out" "wrote cil-com.png"
run_cc 0 plot cil.h5 --what polarity --point 2
expect_in "$TMP/out" "wrote cil-polarity-p2.png"
run_cc 0 plot cil.h5 --what tension --point 2 -o p2.svg
svg_texts p2.svg | grep -F "cil_ablation [mechanisms.cil.plugin=none]" >/dev/null ||
    fail "the title of a point names its values"
run_cc 2 plot cil.h5 --what tension
expect_in "$TMP/err" "choose it with --point N (0 ... 2)"
run_cc 2 plot cil.h5 --what com --point 3
expect_in "$TMP/err" "holds points 0 ... 2"
run_cc 2 plot one.h5 --what com --point 0
expect_in "$TMP/err" "is the file of one run, not a sweep"
# run --ablate: the model and its ablation, told apart by the plugin loaded
run_cc 0 run "$SRC/models/cluster50_random.yaml" --ablate cil --set run.steps=1000 -o abl.h5 --quiet
run_cc 0 plot abl.h5 --what com -o abl.svg
svg_texts abl.svg >abl.txt
for cil in relocate none; do
    [ "$(grep -cxF "mechanisms.cil.plugin=$cil" abl.txt)" -eq 1 ] ||
        fail "the ablation's legend lacks $cil once: $(cat abl.txt)"
done

# --- sizes and dpi --------------------------------------------------------
run_cc 0 plot one.h5 --what com -o d.png
[ "$(png_info d.png)" = "960 640 96" ] || fail "default PNG: $(png_info d.png)"
run_cc 0 plot one.h5 --what com --size 3.5x2.5in --dpi 300 --font-size 7 -o s.png
[ "$(png_info s.png)" = "1050 750 300" ] || fail "--size 3.5x2.5in --dpi 300: $(png_info s.png)"
run_cc 0 plot one.h5 --what tension --size 1200x800px -o px.png
[ "$(png_info px.png)" = "1200 800 96" ] || fail "--size 1200x800px: $(png_info px.png)"
run_cc 0 plot one.h5 --what com --size 8.89x6.35cm -o cm.svg
grep -F 'width="252pt" height="180pt"' cm.svg >/dev/null || fail "--size in cm: $(head -c 300 cm.svg)"
run_cc 2 plot one.h5 --what com --size 6x4
expect_in "$TMP/err" "did you mean 6x4in?"
run_cc 2 plot one.h5 --what com --size 200x1in
run_cc 2 plot one.h5 --what com --dpi 0
run_cc 2 plot one.h5 --what com --size 50x50in --dpi 2400
expect_in "$TMP/err" "larger than 16384 px"

# --- captions: the colour range, the warning under 3 samples ----------------
run_cc 0 plot one.h5 --what traction -o tr.svg
svg_texts tr.svg >tr.txt
# the 99.5th percentile rounded up to a tick: some values beyond, at most 0.5 %
"$PY" - tr.txt <<'PY' || fail "traction caption: $(grep range tr.txt)"
import re, sys
line = [l for l in open(sys.argv[1]) if l.startswith("colour range")][0]
m = re.search(r"; (\d+) of (\d+) values", line)
beyond, total = int(m.group(1)), int(m.group(2))
assert 0 < beyond <= 0.005 * total, line
PY
# the bars are one embedded image, not a path per cell and frame
[ "$(grep -c '<image' tr.svg)" -eq 1 ] || fail "a kymograph's bars are not one image"
[ "$(grep -o '<path' tr.svg | wc -l)" -lt 300 ] || fail "a kymograph drawn as thousands of paths"
run_cc 0 plot one.h5 --what tension -o te.svg
svg_texts te.svg | grep -F "every value within it" >/dev/null || fail "tension's range is its maximum"
# half-lengths reach L0 up to rounding: not beyond the range L0 ends
run_cc 0 plot one.h5 --what half-length -o hl.svg
svg_texts hl.svg | grep -F "every value within it" >/dev/null || fail "half-length: $(grep -o 'colour range[^<]*' hl.svg)"
svg_texts cmp.svg | grep -F "warning" >/dev/null && fail "warned of 4 samples"
run_cc 0 plot one.h5 --what com -o w.svg
svg_texts w.svg | grep -F "warning: mean ± 1 SD over 1 sample" >/dev/null ||
    fail "no warning on a mean over 1 sample"
run_cc 0 plot one.h5 --what tension-profile -o wp.svg
svg_texts wp.svg | grep -F "warning: mean ± SE over 1 sample" >/dev/null ||
    fail "no warning on a profile over 1 sample"

# --- log axes ----------------------------------------------------------------
run_cc 0 plot relocate.h5 none.h5 --what tension-profile --logy -o log.svg
# every y tick label (the numbers anchored at their end, left of the axis) a
# power of ten times 1, 2 or 5, and at least two of them
"$PY" - log.svg <<'PY' || fail "log ticks"
import math, sys, xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
ticks = []
for t in ET.parse(sys.argv[1]).getroot().iter(ns + "text"):
    if t.get("text-anchor") != "end":
        continue
    try:
        ticks.append(float(t.text.replace("\u2212", "-")))
    except ValueError:
        pass
assert len(ticks) >= 2, ticks
for t in ticks:
    m = t / 10 ** math.floor(math.log10(t))
    assert min(abs(m - k) for k in (1, 2, 5)) < 1e-6, ticks
PY
run_cc 2 plot one.h5 --what tension --logy
expect_in "$TMP/err" "--logy does not apply to --what tension"

# --- a hostile model_sets attribute ------------------------------------------
cp one.h5 bad.h5
"$PY" - bad.h5 <<'PY'
import h5py, sys
with h5py.File(sys.argv[1], "r+") as f:
    del f.attrs["model_sets"]
    f.attrs["model_sets"] = [1, 2, 3]
PY
run_cc 2 plot bad.h5 --what com -o bad.png
expect_in "$TMP/err" "bad.h5:/: attribute 'model_sets' is not one string"
[ ! -e bad.png ] || fail "a picture of a refused file"
echo "plot figures: OK"
