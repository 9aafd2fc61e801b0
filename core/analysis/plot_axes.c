/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drawing helpers (plot.h): the page, text, axes with nice ticks, colour
 * maps and the colour bar. The colour maps are piecewise linear through a
 * few anchor colours: a diverging blue-white-red (ColorBrewer RdBu) and a
 * viridis-like sequential map. */
#include "plot.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cairo-pdf.h>
#include <fontconfig/fontconfig.h>
#include <cairo-svg.h>

#define CC_PLOT_FONT "DejaVu Sans"

int cc_plot_format_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (!dot || strchr(dot, '/')) return -1;
    char ext[8] = {0};
    for (size_t i = 0; i + 1 < sizeof ext && dot[i + 1]; i++)
        ext[i] = (char)tolower((unsigned char)dot[i + 1]);
    if (!strcmp(ext, "png")) return CC_PLOT_PNG;
    if (!strcmp(ext, "svg")) return CC_PLOT_SVG;
    if (!strcmp(ext, "pdf")) return CC_PLOT_PDF;
    return -1;
}

/* Write n bytes to the temporary; the first failure (e.g. EFBIG under a
 * file-size limit, ENOSPC) is kept for the message. */
static int write_all(cc_plot *p, const unsigned char *data, size_t length)
{
    while (length > 0) {
        ssize_t n = write(p->temp.fd, data, length);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (!p->write_errno) p->write_errno = n < 0 ? errno : EIO;
            return -1;
        }
        data += n;
        length -= (size_t)n;
    }
    return 0;
}

static void put_be32(unsigned char *b, uint32_t v)
{
    b[0] = (unsigned char)(v >> 24);
    b[1] = (unsigned char)(v >> 16);
    b[2] = (unsigned char)(v >> 8);
    b[3] = (unsigned char)v;
}

/* The CRC of a PNG chunk (ISO 3309, as the PNG specification defines it). */
static uint32_t png_crc(const unsigned char *b, size_t n)
{
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; i++) {
        c ^= b[i];
        for (int k = 0; k < 8; k++)
            c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xffffffffu;
}

/* The pHYs chunk: the page's pixels per metre, so that a reader knows its dpi. */
static int write_png_dpi(cc_plot *p)
{
    unsigned char chunk[21];
    uint32_t ppm = (uint32_t)lround(p->style.dpi / 0.0254);
    put_be32(chunk, 9);
    memcpy(chunk + 4, "pHYs", 4);
    put_be32(chunk + 8, ppm);
    put_be32(chunk + 12, ppm);
    chunk[16] = 1; /* the unit is the metre */
    put_be32(chunk + 17, png_crc(chunk + 4, 13));
    return write_all(p, chunk, sizeof chunk);
}

/* The bytes of a PNG before its first chunk after the header: the signature
 * (8) and IHDR (25). */
#define PNG_HEAD_BYTES 33

/* cairo's output callback: the bytes go to the temporary file (a PNG with
 * its pHYs chunk after the header), or for SVG to memory, where the text is
 * added when the page closes. */
static cairo_status_t write_to_temp(void *closure, const unsigned char *data, unsigned int length)
{
    cc_plot *p = closure;
    if (p->format == CC_PLOT_SVG) {
        if (p->svg_len + length > p->svg_cap) {
            size_t cap = p->svg_cap ? p->svg_cap : 65536;
            while (cap < p->svg_len + length)
                cap *= 2;
            unsigned char *b = realloc(p->svg, cap);
            if (!b) {
                if (!p->write_errno) p->write_errno = ENOMEM;
                return CAIRO_STATUS_WRITE_ERROR;
            }
            p->svg = b;
            p->svg_cap = cap;
        }
        memcpy(p->svg + p->svg_len, data, length);
        p->svg_len += length;
        return CAIRO_STATUS_SUCCESS;
    }
    size_t n = length;
    if (p->format == CC_PLOT_PNG && p->png_bytes < PNG_HEAD_BYTES &&
        p->png_bytes + n >= PNG_HEAD_BYTES) {
        size_t head = PNG_HEAD_BYTES - p->png_bytes;
        if (write_all(p, data, head) != 0 || write_png_dpi(p) != 0) return CAIRO_STATUS_WRITE_ERROR;
        data += head;
        n -= head;
        p->png_bytes += head;
    }
    p->png_bytes += n;
    return write_all(p, data, n) == 0 ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/* A white page on p->surface, drawn in layout units; 0, or -1 with err set
 * (p->surface freed). */
static int start_page(cc_plot *p, cc_error *err)
{
    if (cairo_surface_status(p->surface) != CAIRO_STATUS_SUCCESS) {
        cc_error_set(err, "%s: cannot create the picture: %s", p->path,
                     cairo_status_to_string(cairo_surface_status(p->surface)));
        cairo_surface_destroy(p->surface);
        p->surface = NULL;
        return -1;
    }
    p->cr = cairo_create(p->surface);
    cairo_set_source_rgb(p->cr, 1, 1, 1);
    cairo_paint(p->cr);
    cairo_scale(p->cr, p->unit, p->unit);
    cairo_select_font_face(p->cr, CC_PLOT_FONT, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    return 0;
}

static int within(double v, double lo, double hi)
{
    return isfinite(v) && v >= lo && v <= hi;
}

int cc_plot_style_check(const cc_plot_style *in, cc_plot_style *out, cc_error *err)
{
    cc_plot_style s = {0};
    if (in) s = *in;
    if (s.width == 0 && s.height == 0) {
        s.width = CC_PLOT_DEFAULT_WIDTH;
        s.height = CC_PLOT_DEFAULT_HEIGHT;
    }
    if (s.dpi == 0) s.dpi = CC_PLOT_DEFAULT_DPI;
    if (s.font_size == 0) s.font_size = CC_PLOT_DEFAULT_FONT;
    if (!within(s.width, CC_PLOT_MIN_INCHES, CC_PLOT_MAX_INCHES) ||
        !within(s.height, CC_PLOT_MIN_INCHES, CC_PLOT_MAX_INCHES))
        return cc_error_set(err, "--size %g x %g in: each side must be from %g to %g inches",
                            s.width, s.height, CC_PLOT_MIN_INCHES, CC_PLOT_MAX_INCHES);
    if (!within(s.dpi, CC_PLOT_MIN_DPI, CC_PLOT_MAX_DPI))
        return cc_error_set(err, "--dpi %g: must be from %g to %g", s.dpi, CC_PLOT_MIN_DPI,
                            CC_PLOT_MAX_DPI);
    if (!within(s.font_size, CC_PLOT_MIN_FONT, CC_PLOT_MAX_FONT))
        return cc_error_set(err, "--font-size %g: must be from %g to %g points", s.font_size,
                            CC_PLOT_MIN_FONT, CC_PLOT_MAX_FONT);
    if (s.width * s.dpi > CC_PLOT_MAX_PIXELS || s.height * s.dpi > CC_PLOT_MAX_PIXELS)
        return cc_error_set(err,
                            "--size and --dpi: a PNG of %.0f x %.0f px is larger than %d px a side",
                            s.width * s.dpi, s.height * s.dpi, CC_PLOT_MAX_PIXELS);
    *out = s;
    return 0;
}

int cc_plot_parse_size(const char *text, double dpi, double *width, double *height, cc_error *err)
{
    if (dpi == 0) dpi = CC_PLOT_DEFAULT_DPI;
    char *end;
    errno = 0;
    double w = strtod(text, &end);
    int ok = end != text && (*end == 'x' || *end == 'X');
    double h = 0;
    if (ok) {
        const char *hs = end + 1;
        h = strtod(hs, &end);
        ok = end != hs && errno == 0;
    }
    double per_inch = 0;
    if (ok && !strcmp(end, "in"))
        per_inch = 1;
    else if (ok && !strcmp(end, "cm"))
        per_inch = 2.54;
    else if (ok && (!strcmp(end, "px") || !*end))
        per_inch = dpi;
    if (!per_inch || !(w > 0) || !(h > 0) || !isfinite(w) || !isfinite(h))
        return cc_error_set(err,
                            "--size '%s': expected WIDTHxHEIGHT followed by in, cm or px "
                            "(px when there is no unit), e.g. 6x4in or 1200x800px",
                            text);
    *width = w / per_inch;
    *height = h / per_inch;
    if (per_inch == dpi && (*width < CC_PLOT_MIN_INCHES || *height < CC_PLOT_MIN_INCHES) &&
        w < 100 && h < 100)
        return cc_error_set(err,
                            "--size '%s': %g x %g px is smaller than %g inch a side at %g "
                            "dpi; did you mean %gx%gin?",
                            text, w, h, CC_PLOT_MIN_INCHES, dpi, w, h);
    return 0;
}

int cc_plot_open_style(cc_plot *p, const char *path, const cc_plot_style *style, cc_error *err)
{
    memset(p, 0, sizeof *p);
    p->temp.fd = -1;
    if (cc_plot_style_check(style, &p->style, err) != 0) return -1;
    int format = cc_plot_format_of(path);
    if (format < 0)
        return cc_error_set(err, "%s: the picture's name must end in .png, .svg or .pdf", path);
    p->format = (cc_plot_format)format;
    /* text of size 12 in the layout is font_size points */
    double per_point = p->format == CC_PLOT_PNG ? p->style.dpi / 72.0 : 1.0;
    p->unit = p->style.font_size / 12.0 * per_point;
    double dev_w =
        p->format == CC_PLOT_PNG ? round(p->style.width * p->style.dpi) : p->style.width * 72.0;
    double dev_h =
        p->format == CC_PLOT_PNG ? round(p->style.height * p->style.dpi) : p->style.height * 72.0;
    p->width = dev_w / p->unit;
    p->height = dev_h / p->unit;
    snprintf(p->path, sizeof p->path, "%s", path);
    if (cc_temp_open(&p->temp, "picture", path, err) != 0) return -1;
    p->to_file = 1;
    switch (p->format) {
    case CC_PLOT_PNG:
        p->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)dev_w, (int)dev_h);
        break;
    case CC_PLOT_SVG:
        p->surface = cairo_svg_surface_create_for_stream(write_to_temp, p, dev_w, dev_h);
        break;
    case CC_PLOT_PDF:
        p->surface = cairo_pdf_surface_create_for_stream(write_to_temp, p, dev_w, dev_h);
        break;
    }
    if (start_page(p, err) != 0) {
        cc_temp_discard(&p->temp);
        p->to_file = 0;
        return -1;
    }
    return 0;
}

int cc_plot_open(cc_plot *p, const char *path, double width, double height, cc_error *err)
{
    cc_plot_style s = {0};
    s.width = width / CC_PLOT_DEFAULT_DPI;
    s.height = height / CC_PLOT_DEFAULT_DPI;
    return cc_plot_open_style(p, path, &s, err);
}

int cc_plot_open_image(cc_plot *p, double width, double height, double scale, cc_error *err)
{
    memset(p, 0, sizeof *p);
    p->temp.fd = -1;
    p->format = CC_PLOT_PNG;
    cc_plot_style_check(NULL, &p->style, NULL);
    p->width = width;
    p->height = height;
    p->unit = scale;
    snprintf(p->path, sizeof p->path, "(image in memory)");
    int w = (int)ceil(width * scale), h = (int)ceil(height * scale);
    p->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w > 0 ? w : 1, h > 0 ? h : 1);
    if (start_page(p, err) != 0) return -1;
    return 0;
}

/* The message of a failed write: the error the output callback saw, else
 * cairo's status. */
static int write_failed(cc_plot *p, cairo_status_t st, cc_error *err)
{
    if (p->write_errno)
        return cc_error_set(err, "cannot write the picture '%s': %s", p->path,
                            strerror(p->write_errno));
    return cc_error_set(err, "cannot write the picture '%s': %s", p->path,
                        cairo_status_to_string(st));
}

static void free_texts(cc_plot *p)
{
    for (size_t i = 0; i < p->n_texts; i++)
        free(p->texts[i].text);
    free(p->texts);
    free(p->svg);
    p->texts = NULL;
    p->svg = NULL;
    p->n_texts = p->cap_texts = p->svg_len = p->svg_cap = 0;
}

/* Free p's cairo objects and its temporary file without writing. */
static void abandon(cc_plot *p)
{
    if (p->cr) cairo_destroy(p->cr);
    if (p->surface) cairo_surface_destroy(p->surface);
    p->cr = NULL;
    p->surface = NULL;
    if (p->to_file) cc_temp_discard(&p->temp);
    p->to_file = 0;
    free_texts(p);
}

/* text as XML character data: & < > " escaped (the text is valid UTF-8
 * without control characters, see displayable) */
static int write_escaped(cc_plot *p, FILE *f, const char *text)
{
    (void)p;
    for (const char *c = text; *c; c++) {
        int rc = *c == '&'   ? fputs("&amp;", f)
                 : *c == '<' ? fputs("&lt;", f)
                 : *c == '>' ? fputs("&gt;", f)
                 : *c == '"' ? fputs("&quot;", f)
                             : fputc(*c, f);
        if (rc == EOF) return -1;
    }
    return 0;
}

/* cairo's SVG document with the kept text items as <text> elements before
 * its end, into the temporary: 0, or -1 (p->write_errno says why). */
static int write_svg(cc_plot *p)
{
    static const char end_tag[] = "</svg>";
    size_t cut = p->svg_len;
    for (size_t i = p->svg_len; i >= sizeof end_tag - 1; i--)
        if (!memcmp(p->svg + i - (sizeof end_tag - 1), end_tag, sizeof end_tag - 1)) {
            cut = i - (sizeof end_tag - 1);
            break;
        }
    if (cut == p->svg_len) {
        p->write_errno = EIO; /* cairo wrote no document */
        return -1;
    }
    char *mem = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&mem, &len);
    if (!f) {
        p->write_errno = errno ? errno : ENOMEM;
        return -1;
    }
    int rc = fprintf(f, "<g font-family=\"%s\" id=\"text\">\n", CC_PLOT_FONT) < 0;
    static const char *const anchor[] = {"start", "middle", "end"};
    for (size_t i = 0; rc == 0 && i < p->n_texts; i++) {
        const cc_plot_svg_text *t = &p->texts[i];
        rc |= fprintf(f,
                      "<text x=\"%.3f\" y=\"%.3f\" font-size=\"%.3f\" text-anchor=\"%s\" "
                      "fill=\"rgb(%d,%d,%d)\"%s",
                      t->x, t->y, t->size, anchor[t->anchor], (int)lround(255 * t->rgb[0]),
                      (int)lround(255 * t->rgb[1]), (int)lround(255 * t->rgb[2]),
                      t->bold ? " font-weight=\"bold\"" : "") < 0;
        if (t->vertical) rc |= fprintf(f, " transform=\"rotate(-90 %.3f %.3f)\"", t->x, t->y) < 0;
        rc |= fputs(" xml:space=\"preserve\">", f) == EOF;
        rc |= write_escaped(p, f, t->text) != 0;
        rc |= fputs("</text>\n", f) == EOF;
    }
    rc |= fputs("</g>\n", f) == EOF;
    if (fclose(f) != 0) rc = 1;
    if (rc) {
        free(mem);
        p->write_errno = ENOMEM;
        return -1;
    }
    rc = write_all(p, p->svg, cut) != 0 || write_all(p, (unsigned char *)mem, len) != 0 ||
         write_all(p, p->svg + cut, p->svg_len - cut) != 0;
    free(mem);
    return rc ? -1 : 0;
}

int cc_plot_close(cc_plot *p, cc_error *err)
{
    int rc = 0;
    if (!p->surface) {
        free_texts(p);
        return 0;
    }
    cairo_status_t st = cairo_status(p->cr);
    if (st != CAIRO_STATUS_SUCCESS)
        rc = cc_error_set(err, "%s: drawing failed: %s", p->path, cairo_status_to_string(st));
    if (rc == 0 && p->text_failed) rc = cc_error_set(err, "%s: out of memory", p->path);
    cairo_destroy(p->cr);
    p->cr = NULL;
    if (rc == 0 && p->to_file && p->format == CC_PLOT_PNG) {
        st = cairo_surface_write_to_png_stream(p->surface, write_to_temp, p);
        if (st != CAIRO_STATUS_SUCCESS) rc = write_failed(p, st, err);
    }
    cairo_surface_finish(p->surface);
    st = cairo_surface_status(p->surface);
    if (rc == 0 && st != CAIRO_STATUS_SUCCESS) rc = write_failed(p, st, err);
    if (rc == 0 && p->to_file && p->format == CC_PLOT_SVG && write_svg(p) != 0)
        rc = write_failed(p, CAIRO_STATUS_WRITE_ERROR, err);
    if (rc == 0 && p->write_errno) rc = write_failed(p, st, err);
    cairo_surface_destroy(p->surface);
    p->surface = NULL;
    free_texts(p);
    if (p->to_file) {
        if (rc == 0)
            rc = cc_temp_publish(&p->temp, err);
        else
            cc_temp_discard(&p->temp);
        p->to_file = 0;
    }
    return rc;
}

size_t cc_plot_utf8_char(const unsigned char *s, size_t n)
{
    if (n == 0) return 0;
    unsigned c = s[0];
    if (c < 0x80) return 1;
    size_t len = c >= 0xc2 && c <= 0xdf   ? 2
                 : c >= 0xe0 && c <= 0xef ? 3
                 : c >= 0xf0 && c <= 0xf4 ? 4
                                          : 0;
    if (len == 0 || len > n) return 0;
    for (size_t i = 1; i < len; i++)
        if ((s[i] & 0xc0) != 0x80) return 0;
    /* overlong forms, surrogates, beyond U+10FFFF */
    if (c == 0xe0 && s[1] < 0xa0) return 0;
    if (c == 0xed && s[1] > 0x9f) return 0;
    if (c == 0xf0 && s[1] < 0x90) return 0;
    if (c == 0xf4 && s[1] > 0x8f) return 0;
    return len;
}

/* text as cairo accepts it: valid UTF-8 (any other byte shown as '?'),
 * cut at a character to fit out */
static void displayable(char *out, size_t size, const char *text)
{
    size_t o = 0, n = strlen(text);
    const unsigned char *s = (const unsigned char *)text;
    for (size_t i = 0; i < n;) {
        size_t len = cc_plot_utf8_char(s + i, n - i);
        if (len == 1 && (s[i] < 0x20 || s[i] == 0x7f)) len = 0; /* a control character */
        size_t take = len ? len : 1;
        if (o + take >= size) break;
        if (len)
            memcpy(out + o, s + i, len);
        else
            out[o] = '?';
        o += take;
        i += take;
    }
    out[o] = 0;
}

/* Keep a text item of an SVG page at (x, y) of the current user space (its
 * anchor point as ha says), in the current colour. */
static void keep_text(cc_plot *p, double x, double y, double size, double ha, int vertical,
                      int bold, const char *text)
{
    if (p->n_texts == p->cap_texts) {
        size_t cap = p->cap_texts ? 2 * p->cap_texts : 64;
        cc_plot_svg_text *t = realloc(p->texts, cap * sizeof *t);
        if (!t) {
            p->text_failed = 1;
            return;
        }
        p->texts = t;
        p->cap_texts = cap;
    }
    cc_plot_svg_text *t = &p->texts[p->n_texts];
    memset(t, 0, sizeof *t);
    t->anchor = ha <= 0.25 ? 0 : ha >= 0.75 ? 2 : 1;
    /* x is where the text starts; the anchor is its start, middle or end */
    cairo_text_extents_t te;
    cairo_text_extents(p->cr, text, &te);
    double px = x + (t->anchor == 0 ? 0 : t->anchor == 1 ? 0.5 : 1) * te.x_advance, py = y;
    cairo_user_to_device(p->cr, &px, &py);
    double sx = size, sy = 0;
    cairo_user_to_device_distance(p->cr, &sx, &sy);
    t->x = px;
    t->y = py;
    t->size = hypot(sx, sy);
    t->vertical = vertical;
    t->bold = bold;
    double a = 1;
    if (cairo_pattern_get_rgba(cairo_get_source(p->cr), &t->rgb[0], &t->rgb[1], &t->rgb[2], &a) !=
        CAIRO_STATUS_SUCCESS)
        t->rgb[0] = t->rgb[1] = t->rgb[2] = 0;
    t->text = strdup(text);
    if (!t->text) {
        p->text_failed = 1;
        return;
    }
    p->n_texts++;
}

void cc_plot_text(cc_plot *p, double x, double y, double size, double ha, double va, int vertical,
                  int bold, const char *text)
{
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_select_font_face(cr, CC_PLOT_FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t te;
    cairo_font_extents_t fe;
    char shown[1024];
    displayable(shown, sizeof shown, text);
    text = shown;
    cairo_text_extents(cr, text, &te);
    cairo_font_extents(cr, &fe);
    cairo_translate(cr, x, y);
    if (vertical) cairo_rotate(cr, -2 * atan(1.0));
    /* va: 0 top (ascent below y), 0.5 middle of the capitals, 1 baseline */
    double dy = va <= 0 ? fe.ascent : va >= 1 ? 0 : 0.5 * (fe.ascent - fe.descent) * 0.85;
    if (p->format == CC_PLOT_SVG && p->to_file) {
        keep_text(p, -ha * te.x_advance, dy, size, ha, vertical, bold, text);
        cairo_restore(cr);
        return;
    }
    cairo_move_to(cr, -ha * te.x_advance, dy);
    cairo_show_text(cr, text);
    cairo_restore(cr);
}

void cc_plot_release_caches(void)
{
    cairo_debug_reset_static_data();
    FcFini();
}

double cc_plot_fraction(double v, double lo, double hi)
{
    if (!isfinite(lo) || !isfinite(hi) || !(hi > lo) || isnan(v)) return NAN;
    if (isinf(v)) return v;            /* off the page on its side */
    double d = v - lo, span = hi - lo; /* span > 0: distinct doubles differ */
    if (isfinite(d) && isfinite(span)) return d / span;
    return (0.5 * v - 0.5 * lo) / (0.5 * hi - 0.5 * lo); /* exact halves of large numbers */
}

double cc_plot_scale_to(double fraction, double c0, double c1)
{
    /* NaN goes far off the page (fmax drops it), like any far-away value */
    double f = fmin(fmax(fraction, -1000.0), 1001.0);
    return c0 + f * (c1 - c0);
}

void cc_plot_range(double *lo, double *hi, double pad, int keep_zero)
{
    if (!isfinite(*lo) || !isfinite(*hi)) *lo = 0, *hi = 1;
    if (*hi < *lo) {
        double t = *lo;
        *lo = *hi;
        *hi = t;
    }
    if (keep_zero) {
        if (*lo > 0) *lo = 0;
        if (*hi < 0) *hi = 0;
    }
    if (!(*hi > *lo)) { /* a constant: widened around itself */
        double c = *lo, d = fmax(0.5, 0.05 * fabs(c));
        *lo = fmax(c - d, -DBL_MAX);
        *hi = fmin(c + d, DBL_MAX);
        if (keep_zero && c == 0) *lo = 0;
    }
    if (!(pad > 0) || pad > 0.5) pad = pad > 0.5 ? 0.5 : 0;
    double w = pad * *hi - pad * *lo; /* each term below DBL_MAX / 2: no overflow */
    if (!(keep_zero && *lo == 0)) *lo = fmax(*lo - w, -DBL_MAX);
    *hi = fmin(*hi + w, DBL_MAX);
}

double cc_plot_tick_step(double lo, double hi, int target)
{
    if (!isfinite(lo) || !isfinite(hi)) return 0;
    if (hi < lo) {
        double t = lo;
        lo = hi;
        hi = t;
    }
    double half = 0.5 * hi - 0.5 * lo; /* half the span, without overflow */
    if (!(half > 0)) return 0;
    double raw = 2 * (half / (target > 0 ? target : 5));
    if (!isfinite(raw)) raw = DBL_MAX;
    if (!(raw >= DBL_MIN)) return 0; /* subnormal: no power of ten to round to */
    double mag = pow(10, floor(log10(raw)));
    if (!(mag > 0) || !isfinite(mag)) return 0;
    double norm = raw / mag;
    double step = (norm < 1.5 ? 1 : norm < 3.5 ? 2 : norm < 7.5 ? 5 : 10) * mag;
    return isfinite(step) ? step : mag;
}

int cc_plot_ticks(double lo, double hi, int target, double *ticks, int max, double *step)
{
    *step = 0;
    if (max > CC_PLOT_MAX_TICKS) max = CC_PLOT_MAX_TICKS;
    if (max < 1 || !isfinite(lo) || !isfinite(hi)) return 0;
    if (hi < lo) {
        double t = lo;
        lo = hi;
        hi = t;
    }
    double s = cc_plot_tick_step(lo, hi, target);
    if (s > 0) {
        double first = ceil(lo / s) * s, end = fmin(hi + s * 1e-9, DBL_MAX);
        int n = 0, ok = isfinite(first);
        /* at most max + 1 rounds: the last one only to see the end */
        for (int k = 0; ok && k <= max; k++) {
            double v = first + k * s;
            if (!isfinite(k * s)) v = 2 * (0.5 * first + k * (0.5 * s)); /* near DBL_MAX */
            if (v > end) break;
            if (n == max || !isfinite(v) || (n > 0 && !(v > ticks[n - 1])))
                ok = 0;
            else
                ticks[n++] = v;
        }
        if (ok && n >= 2) {
            *step = s;
            return n;
        }
    }
    ticks[0] = lo; /* no step advances through the range: its ends */
    if (!(hi > lo) || max < 2) return 1;
    ticks[1] = hi;
    return 2;
}

void cc_plot_tick_label(char *buf, size_t size, double v, double step, double scale)
{
    if (step > 0 && fabs(v) < step * 1e-6) v = 0;
    if (step > 0 && step >= 1e-4 && scale < 1e7) {
        int decimals = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
        if (decimals > 6) decimals = 6;
        snprintf(buf, size, "%.*f", decimals, v);
    } else {
        /* significant digits down to the step (all of them for the ends) */
        int digits = 17;
        if (step > 0 && scale > 0 && isfinite(scale))
            digits = (int)(floor(log10(scale)) - floor(log10(step))) + 1;
        if (digits < 1) digits = 1;
        if (digits > 17) digits = 17;
        snprintf(buf, size, "%.*g", digits, v);
    }
    if (buf[0] == '-') { /* a proper minus sign */
        char tmp[64];
        snprintf(tmp, sizeof tmp, "\xe2\x88\x92%s", buf + 1);
        snprintf(buf, size, "%s", tmp);
    }
}

/* The ticks of [lo, hi] for about `target` (see cc_plot_ticks), with what
 * their labels need: the step and the magnitude of the range. */
typedef struct tick_set {
    double v[CC_PLOT_MAX_TICKS];
    int n;
    double step, scale; /* for the labels */
    int ends;           /* only the ends of the range */
} tick_set;

static void tick_set_of(tick_set *t, double lo, double hi, int target)
{
    t->n = cc_plot_ticks(lo, hi, target, t->v, CC_PLOT_MAX_TICKS, &t->step);
    t->scale = fmax(fabs(lo), fabs(hi));
    /* the ends alone: labelled to a tenth of the range */
    t->ends = !(t->step > 0);
    if (t->ends) t->step = fmax((0.5 * hi - 0.5 * lo) / 5, 0);
}

static double advance_of(cc_plot *p, const char *text, double size, int bold)
{
    cairo_save(p->cr);
    cairo_select_font_face(p->cr, CC_PLOT_FONT, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(p->cr, size);
    cairo_text_extents_t te;
    cairo_text_extents(p->cr, text, &te);
    cairo_restore(p->cr);
    return te.x_advance;
}

/* text made to fit in `room` layout units: at a size from `size` down to
 * half of it, and when it does not fit even so, cut at a character with
 * "..." after it; the size, the text in out. */
static double fitting(cc_plot *p, const char *text, double size, int bold, double room, char *out,
                      size_t out_size)
{
    displayable(out, out_size, text);
    double w = advance_of(p, out, size, bold);
    if (w <= room || !(w > 0)) return size;
    double fit = fmax(size * room / w, 0.5 * size);
    size_t len = strlen(out);
    while (len > 0 && advance_of(p, out, fit, bold) > room) {
        do /* back to the start of a character */
            len--;
        while (len > 0 && ((unsigned char)out[len] & 0xc0) == 0x80);
        if (len + 4 > out_size) continue;
        memcpy(out + len, "\xe2\x80\xa6", 4); /* an ellipsis */
    }
    return fit;
}

void cc_plot_log_range(double *lo, double *hi, double pad)
{
    if (!(*hi > 0) || !isfinite(*hi)) *lo = 1, *hi = 10;
    if (!(*lo > 0) || !isfinite(*lo) || *lo > *hi) *lo = *hi / 10;
    double a = log10(*lo), b = log10(*hi);
    if (b - a < 1) { /* at least a decade, around the data */
        double mid = 0.5 * (a + b);
        a = mid - 0.5;
        b = mid + 0.5;
    }
    double w = pad * (b - a);
    a -= w;
    b += w;
    *lo = fmax(pow(10, a), DBL_MIN);
    *hi = fmin(pow(10, b), DBL_MAX);
}

/* The ticks of a log axis [lo, hi] (lo > 0): 1, 2, 5 x 10^k when the range
 * spans fewer than 3 decades, else every decade (every k-th when there are
 * many); the count. */
static int log_ticks(double lo, double hi, double *v, int max)
{
    int a = (int)floor(log10(lo)), b = (int)ceil(log10(hi)), n = 0;
    int decades = b - a;
    static const double mant[3] = {1, 2, 5};
    int every = decades > 10 ? (decades + 9) / 10 : 1;
    for (int k = a; k <= b && n < max; k++) {
        if (decades >= 3 && (k - a) % every != 0) continue;
        for (int m = 0; m < (decades < 3 ? 3 : 1) && n < max; m++) {
            double t = mant[m] * pow(10, k);
            if (t >= lo * (1 - 1e-9) && t <= hi * (1 + 1e-9)) v[n++] = t;
        }
    }
    return n;
}

void cc_plot_axes(cc_plot *p, const cc_plot_area *a, const char *xlabel, const char *ylabel,
                  const char *title)
{
    cairo_t *cr = p->cr;
    char buf[64];
    cairo_save(cr);
    cairo_set_line_width(cr, 1);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_rectangle(cr, a->x0 + 0.5, a->y0 + 0.5, a->x1 - a->x0 - 1, a->y1 - a->y0 - 1);
    cairo_stroke(cr);
    tick_set t;
    tick_set_of(&t, a->xmin, a->xmax, (int)((a->x1 - a->x0) / 90));
    for (int k = 0; k < t.n; k++) {
        double x = floor(cc_plot_px(a, t.v[k])) + 0.5;
        cairo_move_to(cr, x, a->y1);
        cairo_line_to(cr, x, a->y1 + 5);
        cairo_stroke(cr);
        cc_plot_tick_label(buf, sizeof buf, t.v[k], t.step, t.scale);
        cc_plot_text(p, x, a->y1 + 8, 12, !t.ends ? 0.5 : k == 0 ? 0 : 1, 0, 0, 0, buf);
    }
    if (a->logy && a->ymin > 0 && a->ymax > a->ymin) {
        t.n = log_ticks(a->ymin, a->ymax, t.v, CC_PLOT_MAX_TICKS);
        for (int k = 0; k < t.n; k++) {
            double y = floor(cc_plot_py(a, t.v[k])) + 0.5;
            cairo_move_to(cr, a->x0, y);
            cairo_line_to(cr, a->x0 - 5, y);
            cairo_stroke(cr);
            snprintf(buf, sizeof buf, "%g", t.v[k]);
            cc_plot_text(p, a->x0 - 8, y, 12, 1, 0.5, 0, 0, buf);
        }
    } else {
        tick_set_of(&t, a->ymin, a->ymax, (int)((a->y1 - a->y0) / 60));
        for (int k = 0; k < t.n; k++) {
            double y = floor(cc_plot_py(a, t.v[k])) + 0.5;
            cairo_move_to(cr, a->x0, y);
            cairo_line_to(cr, a->x0 - 5, y);
            cairo_stroke(cr);
            cc_plot_tick_label(buf, sizeof buf, t.v[k], t.step, t.scale);
            cc_plot_text(p, a->x0 - 8, y, 12, 1, 0.5, 0, 0, buf);
        }
    }
    cairo_restore(cr);
    if (xlabel) cc_plot_text(p, 0.5 * (a->x0 + a->x1), a->y1 + 30, 14, 0.5, 0, 0, 0, xlabel);
    if (ylabel) cc_plot_text(p, a->x0 - 62, 0.5 * (a->y0 + a->y1), 14, 0.5, 0, 1, 0, ylabel);
    if (p->style.title) title = p->style.title;
    if (title && !p->style.no_title) { /* smaller when long, to stay on the page */
        char shown[1024];
        double size = fitting(p, title, 15, 1, p->width - a->x0 - 6, shown, sizeof shown);
        cc_plot_text(p, a->x0, a->y0 - 14, size, 0, 1, 0, 1, shown);
    }
}

#define CMAP_ANCHORS 11 /* colours of each map, evenly spaced from 0 to 1 */
static const double diverging[CMAP_ANCHORS][3] = {
    {0.020, 0.188, 0.380}, {0.129, 0.400, 0.675}, {0.263, 0.576, 0.765}, {0.573, 0.773, 0.871},
    {0.820, 0.898, 0.941}, {0.969, 0.969, 0.969}, {0.992, 0.859, 0.780}, {0.957, 0.647, 0.510},
    {0.839, 0.376, 0.302}, {0.698, 0.094, 0.169}, {0.404, 0.000, 0.122},
};
static const double sequential[CMAP_ANCHORS][3] = {
    {0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530}, {0.207, 0.372, 0.553},
    {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551}, {0.135, 0.659, 0.518}, {0.267, 0.749, 0.441},
    {0.478, 0.821, 0.318}, {0.741, 0.873, 0.150}, {0.993, 0.906, 0.144},
};

void cc_plot_cmap(cc_cmap map, double t, double rgb[3])
{
    const double(*c)[3] = map == CC_CMAP_DIVERGING ? diverging : sequential;
    const int n = CMAP_ANCHORS;
    if (!(t > 0)) t = 0;
    if (t > 1) t = 1;
    double u = t * (n - 1);
    int i = (int)floor(u);
    if (i >= n - 1) i = n - 2;
    double w = u - i;
    for (int k = 0; k < 3; k++)
        rgb[k] = c[i][k] * (1 - w) + c[i + 1][k] * w;
}

void cc_plot_colorbar_extend(cc_plot *p, double x, double y, double w, double h, cc_cmap map,
                             double vmin, double vmax, const char *label, int extend_low,
                             int extend_high)
{
    cairo_t *cr = p->cr;
    cairo_save(cr);
    /* the map is linear between its anchors: a gradient through them is exact */
    cairo_pattern_t *grad = cairo_pattern_create_linear(0, y + h, 0, y);
    for (int i = 0; i <= CMAP_ANCHORS - 1; i++) {
        double rgb[3], t = (double)i / (CMAP_ANCHORS - 1);
        cc_plot_cmap(map, t, rgb);
        cairo_pattern_add_color_stop_rgb(grad, t, rgb[0], rgb[1], rgb[2]);
    }
    cairo_set_source(cr, grad);
    cairo_rectangle(cr, x, y, w, h);
    cairo_fill(cr);
    cairo_pattern_destroy(grad);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, floor(x) + 0.5, floor(y) + 0.5, w, h);
    cairo_stroke(cr);
    /* the extend triangles: as tall as the bar is wide, outside its ends */
    for (int end = 0; end < 2; end++) {
        if (!(end ? extend_high : extend_low)) continue;
        double base = end ? floor(y) + 0.5 : floor(y) + 0.5 + h, tip = end ? base - w : base + w;
        double rgb[3];
        cc_plot_cmap(map, end ? 1 : 0, rgb);
        cairo_move_to(cr, floor(x) + 0.5, base);
        cairo_line_to(cr, floor(x) + 0.5 + w, base);
        cairo_line_to(cr, floor(x) + 0.5 + 0.5 * w, tip);
        cairo_close_path(cr);
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
        cairo_stroke(cr);
    }
    if (!(vmax > vmin) || !isfinite(vmin) || !isfinite(vmax)) cc_plot_range(&vmin, &vmax, 0, 0);
    tick_set t;
    tick_set_of(&t, vmin, vmax, (int)(h / 45));
    char buf[64];
    for (int k = 0; k < t.n; k++) {
        double yy = floor(cc_plot_scale_to(cc_plot_fraction(t.v[k], vmin, vmax), y + h, y)) + 0.5;
        cairo_move_to(cr, x + w, yy);
        cairo_line_to(cr, x + w + 4, yy);
        cairo_stroke(cr);
        cc_plot_tick_label(buf, sizeof buf, t.v[k], t.step, t.scale);
        cc_plot_text(p, x + w + 7, yy, 11, 0, 0.5, 0, 0, buf);
    }
    cairo_restore(cr);
    if (label) cc_plot_text(p, x + w + 48, y + h / 2, 13, 0.5, 0, 1, 0, label);
}

void cc_plot_colorbar(cc_plot *p, double x, double y, double w, double h, cc_cmap map, double vmin,
                      double vmax, const char *label)
{
    cc_plot_colorbar_extend(p, x, y, w, h, map, vmin, vmax, label, 0, 0);
}

void cc_plot_swatch(cc_plot *p, double x, double y, const double rgb[3], const char *text)
{
    cc_plot_glyph g = {CC_GLYPH_SWATCH, 0};
    cc_plot_legend_row(p, x, y, rgb, g, text);
}

void cc_plot_set_line_style(cc_plot *p, int style)
{
    static const double dashed[] = {7, 4}, dotted[] = {2, 3};
    if (style == 2)
        cairo_set_dash(p->cr, dashed, 2, 0);
    else if (style == 3)
        cairo_set_dash(p->cr, dotted, 2, 0);
    else
        cairo_set_dash(p->cr, NULL, 0, 0);
}

void cc_plot_legend_row(cc_plot *p, double x, double y, const double rgb[3], cc_plot_glyph g,
                        const char *text)
{
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    if (g.kind == CC_GLYPH_SWATCH) {
        cairo_rectangle(cr, x, y - 8, 18, 16);
        cairo_fill(cr);
    } else if (g.kind != CC_GLYPH_MARKER) {
        cairo_set_line_width(cr, g.kind == CC_GLYPH_DASHED ? 2 : 1.5);
        cc_plot_set_line_style(p, g.kind == CC_GLYPH_DASHED   ? 2
                                  : g.kind == CC_GLYPH_DOTTED ? 3
                                                              : 1);
        cairo_move_to(cr, x - 3, y);
        cairo_line_to(cr, x + 21, y);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
    }
    cairo_restore(cr);
    if (g.kind == CC_GLYPH_MARKER || g.kind == CC_GLYPH_LINE_MARKER)
        cc_plot_marker(p, x + 9, y, g.shape, rgb);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cc_plot_text(p, x + 28, y, 12, 0, 0.5, 0, 0, text);
}

void cc_plot_legend(cc_plot *p, const cc_plot_area *a, int n, const char *const *text,
                    const double (*rgb)[3], const cc_plot_glyph *glyph, double width, int bottom)
{
    double top = bottom ? a->y1 - 14 - 22.0 * n : a->y0 + 6;
    double x = a->x1 - width, y = top + 12;
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, x - 8, top, width, 22.0 * n + 4);
    cairo_fill(cr);
    cairo_restore(cr);
    for (int i = 0; i < n; i++) {
        cc_plot_glyph g = glyph ? glyph[i] : (cc_plot_glyph){CC_GLYPH_SWATCH, 0};
        cc_plot_legend_row(p, x, y + 22.0 * i, rgb[i], g, text[i]);
    }
}

void cc_plot_caption(cc_plot *p, int warning, const char *fmt, ...)
{
    char line[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    cairo_save(p->cr);
    if (warning)
        cairo_set_source_rgb(p->cr, 0.80, 0.25, 0.0);
    else
        cairo_set_source_rgb(p->cr, 0.25, 0.25, 0.25);
    char shown[1024];
    double size = fitting(p, line, 11, 0, p->width - 16, shown, sizeof shown);
    cc_plot_text(p, 8, p->height - 6 - 14.0 * p->n_captions, size, 0, 1, 0, 0, shown);
    cairo_restore(p->cr);
    p->n_captions++;
}

void cc_plot_few_samples(cc_plot *p, long n_samples, const char *what)
{
    if (n_samples >= 3) return;
    if (n_samples <= 1)
        cc_plot_caption(p, 1, "warning: %s over %ld sample: no spread or error bar to show", what,
                        n_samples);
    else
        cc_plot_caption(p, 1,
                        "warning: %s over %ld samples: too few for a reliable spread or error bar",
                        what, n_samples);
}

/* Okabe-Ito, readable by the colour-blind */
static const double palette[][3] = {
    {0.000, 0.447, 0.698}, {0.835, 0.369, 0.000}, {0.000, 0.620, 0.451},
    {0.800, 0.475, 0.655}, {0.337, 0.706, 0.914}, {0.902, 0.624, 0.000},
};

void cc_plot_series_colour(int i, double rgb[3])
{
    const int n = (int)(sizeof palette / sizeof palette[0]);
    int k = ((i % n) + n) % n;
    for (int c = 0; c < 3; c++)
        rgb[c] = palette[k][c];
}

void cc_plot_marker(cc_plot *p, double x, double y, int shape, const double rgb[3])
{
    cairo_t *cr = p->cr;
    const double r = 5;
    cairo_save(cr);
    cairo_new_path(cr);
    switch (((shape % 4) + 4) % 4) {
    case 0:
        cairo_arc(cr, x, y, r, 0, 8 * atan(1.0));
        break;
    case 1:
        cairo_rectangle(cr, x - 0.85 * r, y - 0.85 * r, 1.7 * r, 1.7 * r);
        break;
    case 2:
        cairo_move_to(cr, x, y - 1.15 * r);
        cairo_line_to(cr, x + r, y + 0.75 * r);
        cairo_line_to(cr, x - r, y + 0.75 * r);
        cairo_close_path(cr);
        break;
    default:
        cairo_move_to(cr, x, y - 1.2 * r);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + 1.2 * r);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        break;
    }
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    cairo_restore(cr);
}

void cc_plot_error_bar(cc_plot *p, double x, double y_lo, double y_hi, const double rgb[3])
{
    if (!isfinite(y_lo) || !isfinite(y_hi)) return;
    cairo_t *cr = p->cr;
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0.6 * rgb[0], 0.6 * rgb[1], 0.6 * rgb[2]);
    cairo_set_line_width(cr, 1.2);
    cairo_move_to(cr, x, y_lo);
    cairo_line_to(cr, x, y_hi);
    cairo_move_to(cr, x - 3, y_lo);
    cairo_line_to(cr, x + 3, y_lo);
    cairo_move_to(cr, x - 3, y_hi);
    cairo_line_to(cr, x + 3, y_hi);
    cairo_stroke(cr);
    cairo_restore(cr);
}

int cc_plot_refused(const char *file, cc_error *err)
{
    size_t n = strlen(file);
    if (strncmp(err->message, file, n) != 0) {
        char msg[sizeof err->message];
        snprintf(msg, sizeof msg, "%s", err->message);
        cc_error_set(err, "%s: %s", file, msg);
    }
    return CC_PLOT_BAD_DATA;
}

int cc_plot_end(cc_plot *p, int rc, cc_error *err)
{
    if (rc != 0) {
        abandon(p);
        return rc < 0 ? rc : -1;
    }
    return cc_plot_close(p, err);
}
