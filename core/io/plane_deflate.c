/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The deflate coder of shuffled chunks (plane_deflate.h; the format is
 * RFC 1951, its zlib wrapping RFC 1950). */
#include "plane_deflate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <libdeflate.h>

enum {
    MAX_MATCH = 258,
    WINDOW = 32768,
    N_LITLEN = 286, /* literals, end of block, lengths */
    N_DIST = 30,
    N_CODELEN = 19,
    MAX_STORED = 65535,
    MAX_PLANES = 16,
    NOISE_SAMPLE = 512, /* bytes of a plane that tell noise; smaller planes are coded */
};

static const unsigned short len_base[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                            15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                            67, 83, 99, 115, 131, 163, 195, 227, 258};
static const unsigned char len_extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                            2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const unsigned short dist_base[N_DIST] = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const unsigned char dist_extra[N_DIST] = {0, 0, 0,  0,  1,  1,  2,  2,  3,  3,
                                                 4, 4, 5,  5,  6,  6,  7,  7,  8,  8,
                                                 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
/* The order in which the code-length code's lengths are sent. */
static const unsigned char codelen_order[N_CODELEN] = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                       11, 4,  12, 3, 13, 2, 14, 1, 15};

struct cc_plane_coder {
    double noise;
    size_t max_bytes;
    uint32_t *sym;    /* a block's literals and matches (len << 16 | distance) */
    double *c_log2_c; /* c log2 c for the counts of a plane */
    unsigned char len_code[MAX_MATCH + 1]; /* length -> its code - 257 */
};

cc_plane_coder *cc_plane_coder_new(size_t max_bytes, double noise)
{
    cc_plane_coder *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->noise = noise;
    c->max_bytes = max_bytes;
    c->sym = malloc(max_bytes * sizeof *c->sym);
    size_t most = NOISE_SAMPLE;
    c->c_log2_c = malloc((most + 1) * sizeof *c->c_log2_c);
    if (!c->sym || !c->c_log2_c) {
        cc_plane_coder_free(c);
        return NULL;
    }
    for (size_t k = 0; k <= most; k++)
        c->c_log2_c[k] = k ? (double)k * log2((double)k) : 0;
    for (int code = 0; code < 29; code++) {
        int top = code == 28 ? MAX_MATCH : len_base[code] + (1 << len_extra[code]) - 1;
        for (int len = len_base[code]; len <= top && len <= MAX_MATCH; len++)
            c->len_code[len] = (unsigned char)code;
    }
    return c;
}

void cc_plane_coder_free(cc_plane_coder *c)
{
    if (!c) return;
    free(c->sym);
    free(c->c_log2_c);
    free(c);
}

size_t cc_plane_deflate_bound(size_t n, size_t plane)
{
    size_t planes = plane ? n / plane : 1;
    return 2 + n + 6 * (planes + n / MAX_STORED + 2) + 4 + 16;
}

/* ---- bits out, least significant first ---------------------------------------- */

typedef struct bits {
    unsigned char *out;
    size_t at, size;
    uint64_t acc;
    int n;
    int overflow;
} bits;

static inline void put(bits *b, uint32_t v, int count)
{
    b->acc |= (uint64_t)v << b->n;
    b->n += count;
    if (b->n < 32) return;
    if (b->size - b->at >= 4) {
        unsigned char *o = b->out + b->at;
        o[0] = (unsigned char)b->acc;
        o[1] = (unsigned char)(b->acc >> 8);
        o[2] = (unsigned char)(b->acc >> 16);
        o[3] = (unsigned char)(b->acc >> 24);
        b->at += 4;
    } else {
        b->overflow = 1;
    }
    b->acc >>= 32;
    b->n -= 32;
}

/* Out to the next byte boundary (zero bits). */
static void align(bits *b)
{
    put(b, 0, (8 - (b->n & 7)) & 7);
    while (b->n > 0) {
        if (b->at < b->size)
            b->out[b->at++] = (unsigned char)b->acc;
        else
            b->overflow = 1;
        b->acc >>= 8;
        b->n -= 8;
    }
    b->n = 0;
    b->acc = 0;
}

/* Stored blocks of the n bytes at p (`final`: the last one ends the stream). */
static void put_stored(bits *b, const unsigned char *p, size_t n, int final)
{
    do {
        size_t m = n < MAX_STORED ? n : MAX_STORED;
        put(b, final && m == n, 1);
        put(b, 0, 2);
        align(b);
        if (b->size - b->at < 4 + m) {
            b->overflow = 1;
            return;
        }
        b->out[b->at++] = (unsigned char)(m & 0xff);
        b->out[b->at++] = (unsigned char)(m >> 8);
        b->out[b->at++] = (unsigned char)(~m & 0xff);
        b->out[b->at++] = (unsigned char)((~m >> 8) & 0xff);
        memcpy(b->out + b->at, p, m);
        b->at += m;
        p += m;
        n -= m;
    } while (n > 0);
}

/* ---- Huffman codes ---------------------------------------------------------------- */

/* sym[0..m) in increasing freq[sym] (counts below 2^24), stably: a radix
 * sort of three byte passes. */
static void sort_by_count(int *sym, int m, const uint32_t *freq)
{
    int tmp[N_LITLEN];
    int *from = sym, *to = tmp;
    for (int shift = 0; shift < 24; shift += 8) {
        int start[257] = {0};
        for (int i = 0; i < m; i++)
            start[((freq[from[i]] >> shift) & 0xff) + 1]++;
        if (start[1] == m) continue; /* this byte is 0 throughout */
        for (int v = 0; v < 256; v++)
            start[v + 1] += start[v];
        for (int i = 0; i < m; i++)
            to[start[(freq[from[i]] >> shift) & 0xff]++] = from[i];
        int *t = from;
        from = to;
        to = t;
    }
    if (from != sym) memcpy(sym, from, (size_t)m * sizeof *sym);
}

/* Lengths of a Huffman code for freq[0..n) (n <= N_LITLEN), none longer
 * than limit: while the tree is too deep, the counts are halved. */
static void code_lengths(const uint32_t *freq_in, int n, int limit, unsigned char *len)
{
    uint32_t freq[N_LITLEN];
    int sym[N_LITLEN], parent[2 * N_LITLEN], depth[2 * N_LITLEN];
    uint64_t weight[2 * N_LITLEN];
    memcpy(freq, freq_in, (size_t)n * sizeof *freq);
    for (;;) {
        memset(len, 0, (size_t)n);
        int m = 0;
        for (int i = 0; i < n; i++)
            if (freq[i]) sym[m++] = i;
        if (m == 0) return;
        if (m == 1) {
            len[sym[0]] = 1;
            return;
        }
        sort_by_count(sym, m, freq);
        for (int i = 0; i < m; i++)
            weight[i] = freq[sym[i]];
        /* two queues: the sorted leaves, and the inner nodes as made */
        int leaf = 0, inner = m;
        for (int node = m; node < 2 * m - 1; node++) {
            int pick[2];
            for (int k = 0; k < 2; k++) {
                if (leaf < m && (inner >= node || weight[leaf] <= weight[inner]))
                    pick[k] = leaf++;
                else
                    pick[k] = inner++;
            }
            weight[node] = weight[pick[0]] + weight[pick[1]];
            parent[pick[0]] = parent[pick[1]] = node;
        }
        depth[2 * m - 2] = 0;
        int deepest = 0;
        for (int node = 2 * m - 3; node >= 0; node--) {
            depth[node] = depth[parent[node]] + 1;
            if (node < m && depth[node] > deepest) deepest = depth[node];
        }
        if (deepest <= limit) {
            for (int i = 0; i < m; i++)
                len[sym[i]] = (unsigned char)depth[i];
            return;
        }
        for (int i = 0; i < n; i++)
            if (freq[i]) freq[i] = (freq[i] >> 1) | 1;
    }
}

/* The canonical codes of the lengths, bit-reversed for sending. */
static void codes_of(const unsigned char *len, int n, uint16_t *code)
{
    int count[16] = {0};
    uint32_t next[16];
    for (int i = 0; i < n; i++)
        count[len[i]]++;
    count[0] = 0;
    uint32_t c = 0;
    for (int bits_ = 1; bits_ < 16; bits_++) {
        c = (c + (uint32_t)count[bits_ - 1]) << 1;
        next[bits_] = c;
    }
    for (int i = 0; i < n; i++) {
        if (!len[i]) {
            code[i] = 0;
            continue;
        }
        uint32_t v = next[len[i]]++;
        /* reverse the 16 bits, then drop the 16 - len low ones */
        v = ((v & 0x5555u) << 1) | ((v >> 1) & 0x5555u);
        v = ((v & 0x3333u) << 2) | ((v >> 2) & 0x3333u);
        v = ((v & 0x0f0fu) << 4) | ((v >> 4) & 0x0f0fu);
        v = ((v & 0x00ffu) << 8) | ((v >> 8) & 0x00ffu);
        code[i] = (uint16_t)(v >> (16 - len[i]));
    }
}

/* Two used symbols at least, so that every code is complete. */
static void at_least_two(uint32_t *freq, int n)
{
    int used = 0;
    for (int i = 0; i < n; i++)
        used += freq[i] != 0;
    for (int i = 0; used < 2 && i < n; i++)
        if (!freq[i]) {
            freq[i] = 1;
            used++;
        }
}

/* ---- matching ------------------------------------------------------------------------ */

/* How many of the max bytes at p equal those at q. */
static inline size_t match_length(const unsigned char *p, const unsigned char *q, size_t max)
{
    size_t len = 0;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    while (len + 8 <= max) {
        uint64_t x, y;
        memcpy(&x, p + len, 8);
        memcpy(&y, q + len, 8);
        if (x != y) return len + (size_t)(__builtin_ctzll(x ^ y) >> 3);
        len += 8;
    }
#endif
    while (len < max && p[len] == q[len])
        len++;
    return len;
}

static inline uint64_t load64(const unsigned char *p)
{
    uint64_t v;
    memcpy(&v, p, sizeof v);
    return v;
}

/* 0x80 in each byte of v that is zero, 0 in the others (exact: no carries). */
static inline uint64_t zero_bytes(uint64_t v)
{
    const uint64_t low7 = 0x7f7f7f7f7f7f7f7fULL;
    return ~(((v & low7) + low7) | v) & ~low7;
}

static int dist_code(unsigned d)
{
    int code = N_DIST - 1;
    while (dist_base[code] > d)
        code--;
    return code;
}

/* ---- one block of the planes that are not noise ------------------------------------- */

typedef struct block_code {
    uint32_t freq[N_LITLEN], dfreq[N_DIST], cfreq[N_CODELEN];
    unsigned char len[N_LITLEN], dlen[N_DIST], clen[N_CODELEN];
    uint16_t code[N_LITLEN], dcode[N_DIST], ccode[N_CODELEN];
    unsigned char rle[N_LITLEN + N_DIST], rle_extra[N_LITLEN + N_DIST];
    int n_rle, hlit, hdist, hclen;
    unsigned cand[3]; /* the distances matched */
    unsigned char cand_code[3];
    int n_cand;
} block_code;

/* A block's symbols: a match is length << 16 | 256 + its candidate; a run
 * of n < 2^15 literals (the bytes from `at` < 2^16 on) is
 * LITERALS | n << 16 | at. */
#define LITERALS    0x80000000u
#define RUN_MAX     0x7fffu
#define RUN_OF(s)   (((s) >> 16) & RUN_MAX)
#define RUN_FROM(s) ((s)&0xffffu)

/* n literals from `at` on after the n_sym symbols: the last run grows when
 * they follow it. Returns the number of symbols. */
static inline size_t literals(uint32_t *sym, size_t n_sym, size_t at, size_t n)
{
    if (n == 0) return n_sym;
    if (n_sym > 0 && (sym[n_sym - 1] & LITERALS)) {
        uint32_t last = sym[n_sym - 1], len = RUN_OF(last);
        if (RUN_FROM(last) + len == at && len + n <= RUN_MAX) {
            sym[n_sym - 1] = LITERALS | (uint32_t)(len + n) << 16 | RUN_FROM(last);
            return n_sym;
        }
    }
    sym[n_sym++] = LITERALS | (uint32_t)n << 16 | (uint32_t)at;
    return n_sym;
}

/* The block's literals and matches into c->sym; returns their number. */
static size_t find_matches(cc_plane_coder *c, const unsigned char *in, size_t from, size_t to,
                           size_t period, block_code *bc)
{
    bc->n_cand = 1;
    bc->cand[0] = 1;
    if (period >= 2 && period <= WINDOW) bc->cand[bc->n_cand++] = (unsigned)period;
    if (period >= 2 && 2 * period <= WINDOW) bc->cand[bc->n_cand++] = (unsigned)(2 * period);
    for (int k = 0; k < bc->n_cand; k++)
        bc->cand_code[k] = (unsigned char)dist_code(bc->cand[k]);
    const int n_cand = bc->n_cand;
    const unsigned *cand = bc->cand;
    uint32_t *sym = c->sym;
    size_t n_sym = 0;
    size_t far = cand[n_cand - 1]; /* from here on every candidate is inside the chunk */
    for (size_t i = from; i < to;) {
        const unsigned char *p = in + i;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
        /* Six positions at once: where none starts three bytes equal to a
         * candidate's, they are literals. */
        if (i >= far && i + 8 <= to) {
            uint64_t here = load64(p), starts = 0;
            for (int k = 0; k < n_cand; k++) {
                uint64_t z = zero_bytes(here ^ load64(p - cand[k]));
                starts |= z & (z >> 8) & (z >> 16);
            }
            starts &= 0x0000808080808080ULL;
            size_t run = starts ? (size_t)(__builtin_ctzll(starts) >> 3) : 6;
            for (size_t j = 0; j < run; j++)
                bc->freq[p[j]]++;
            n_sym = literals(sym, n_sym, i, run);
            i += run;
            if (run == 6) continue;
            p = in + i;
        }
#endif
        size_t max = to - i < MAX_MATCH ? to - i : MAX_MATCH, best = 0;
        int best_k = 0;
        if (max >= 3)
            for (int k = 0; k < n_cand; k++) {
                if (cand[k] > i) break;
                const unsigned char *q = p - cand[k];
                if (q[0] != p[0] || q[1] != p[1] || q[2] != p[2]) continue;
                size_t len = 3 + match_length(p + 3, q + 3, max - 3);
                if (len > best) {
                    best = len;
                    best_k = k;
                    if (len == max) break;
                }
            }
        if (best) {
            sym[n_sym++] = (uint32_t)best << 16 | (uint32_t)(256 + best_k);
            bc->freq[257 + c->len_code[best]]++;
            bc->dfreq[bc->cand_code[best_k]]++;
            i += best;
        } else {
            n_sym = literals(sym, n_sym, i, 1);
            bc->freq[p[0]]++;
            i++;
        }
    }
    return n_sym;
}

/* The run-length coding of the code lengths (symbols 16, 17, 18). */
static void code_the_lengths(block_code *bc)
{
    unsigned char all[N_LITLEN + N_DIST];
    int total = bc->hlit + bc->hdist;
    memcpy(all, bc->len, (size_t)bc->hlit);
    memcpy(all + bc->hlit, bc->dlen, (size_t)bc->hdist);
    bc->n_rle = 0;
#define EMIT(s, x)                                                                                 \
    do {                                                                                           \
        bc->rle[bc->n_rle] = (unsigned char)(s);                                                   \
        bc->rle_extra[bc->n_rle++] = (unsigned char)(x);                                           \
        bc->cfreq[s]++;                                                                            \
    } while (0)
    for (int i = 0; i < total;) {
        int v = all[i], run = 1;
        while (i + run < total && all[i + run] == v)
            run++;
        i += run;
        if (v == 0) {
            while (run >= 11) {
                int r = run < 138 ? run : 138;
                EMIT(18, r - 11);
                run -= r;
            }
            if (run >= 3) {
                EMIT(17, run - 3);
                run = 0;
            }
            for (; run > 0; run--)
                EMIT(0, 0);
        } else {
            EMIT(v, 0);
            run--;
            while (run >= 3) {
                int r = run < 6 ? run : 6;
                EMIT(16, r - 3);
                run -= r;
            }
            for (; run > 0; run--)
                EMIT(v, 0);
        }
    }
#undef EMIT
}

/* The codes of a block whose symbols are counted; returns its size in bits. */
static uint64_t make_codes(block_code *bc)
{
    bc->freq[256] = 1; /* end of block */
    at_least_two(bc->dfreq, N_DIST);
    code_lengths(bc->freq, N_LITLEN, 15, bc->len);
    code_lengths(bc->dfreq, N_DIST, 15, bc->dlen);
    bc->hlit = N_LITLEN;
    while (bc->hlit > 257 && !bc->len[bc->hlit - 1])
        bc->hlit--;
    bc->hdist = N_DIST;
    while (bc->hdist > 1 && !bc->dlen[bc->hdist - 1])
        bc->hdist--;
    memset(bc->cfreq, 0, sizeof bc->cfreq);
    code_the_lengths(bc);
    at_least_two(bc->cfreq, N_CODELEN);
    code_lengths(bc->cfreq, N_CODELEN, 7, bc->clen);
    bc->hclen = N_CODELEN;
    while (bc->hclen > 4 && !bc->clen[codelen_order[bc->hclen - 1]])
        bc->hclen--;
    codes_of(bc->len, N_LITLEN, bc->code);
    codes_of(bc->dlen, N_DIST, bc->dcode);
    codes_of(bc->clen, N_CODELEN, bc->ccode);

    uint64_t size = 3 + 5 + 5 + 4 + 3 * (uint64_t)bc->hclen;
    static const unsigned char rle_bits[3] = {2, 3, 7};
    for (int i = 0; i < bc->n_rle; i++)
        size += bc->clen[bc->rle[i]] + (bc->rle[i] >= 16 ? rle_bits[bc->rle[i] - 16] : 0);
    for (int s = 0; s < N_LITLEN; s++)
        size += (uint64_t)bc->freq[s] * (bc->len[s] + (s > 256 ? len_extra[s - 257] : 0));
    for (int s = 0; s < N_DIST; s++)
        size += (uint64_t)bc->dfreq[s] * (bc->dlen[s] + dist_extra[s]);
    return size;
}

static void put_block(bits *b, const cc_plane_coder *c, const block_code *bc,
                      const unsigned char *in, size_t n_sym, int final)
{
    static const unsigned char rle_bits[3] = {2, 3, 7};
    put(b, final, 1);
    put(b, 2, 2); /* dynamic Huffman codes */
    put(b, (uint32_t)(bc->hlit - 257), 5);
    put(b, (uint32_t)(bc->hdist - 1), 5);
    put(b, (uint32_t)(bc->hclen - 4), 4);
    for (int i = 0; i < bc->hclen; i++)
        put(b, bc->clen[codelen_order[i]], 3);
    for (int i = 0; i < bc->n_rle; i++) {
        int s = bc->rle[i];
        put(b, bc->ccode[s], bc->clen[s]);
        if (s >= 16) put(b, bc->rle_extra[i], rle_bits[s - 16]);
    }
    for (size_t i = 0; i < n_sym; i++) {
        uint32_t s = c->sym[i];
        if (s & LITERALS) { /* two codes a call: at most 30 bits */
            const unsigned char *p = in + RUN_FROM(s);
            size_t n = RUN_OF(s), j = 0;
            for (; j + 2 <= n; j += 2) {
                unsigned a = p[j], z = p[j + 1];
                put(b, bc->code[a] | (uint32_t)bc->code[z] << bc->len[a], bc->len[a] + bc->len[z]);
            }
            if (j < n) put(b, bc->code[p[j]], bc->len[p[j]]);
            continue;
        }
        unsigned len = s >> 16, k = (s & 0xffff) - 256, d = bc->cand[k];
        int lc = c->len_code[len], dc = bc->cand_code[k];
        put(b, bc->code[257 + lc], bc->len[257 + lc]);
        if (len_extra[lc]) put(b, len - len_base[lc], len_extra[lc]);
        put(b, bc->dcode[dc], bc->dlen[dc]);
        if (dist_extra[dc]) put(b, d - dist_base[dc], dist_extra[dc]);
    }
    put(b, bc->code[256], bc->len[256]);
}

/* ---- planes ------------------------------------------------------------------------- */

/* Whether deflate would save less than c->noise of a plane of n bytes, by
 * the order-0 entropy of its first NOISE_SAMPLE bytes (corrected for the
 * bias of so small a sample, (K - 1) / (2 N ln 2) bits for K values seen),
 * unless they repeat. */
static int is_noise(const cc_plane_coder *c, const unsigned char *p, size_t n, size_t period)
{
    if (n <= NOISE_SAMPLE) return 0;
    unsigned count[256] = {0};
    for (size_t i = 0; i < NOISE_SAMPLE; i++)
        count[p[i]]++;
    /* bytes equal to the one before or a period back: runs and repeats,
     * which deflate codes in a few bits whatever their entropy (noise
     * shows 1 or 2 in 256) */
    size_t back = period >= 2 && period < n - NOISE_SAMPLE ? period : 1, repeats = 0;
    const unsigned char *q = p + back; /* the sample starts `back` in */
    for (size_t i = 0; i < NOISE_SAMPLE; i++)
        repeats += (q[i] == q[i - 1]) | (q[i] == q[i - back]);
    if (repeats > NOISE_SAMPLE / 4) return 0;
    double bits_ = c->c_log2_c[NOISE_SAMPLE]; /* N log2 N - sum c log2 c: N times the entropy */
    int values = 0;
    for (int v = 0; v < 256; v++) {
        bits_ -= c->c_log2_c[count[v]];
        values += count[v] != 0;
    }
    double bias = (values - 1) / (2 * NOISE_SAMPLE * log(2.0));
    return bits_ / NOISE_SAMPLE + bias >= 8 * (1 - c->noise);
}

size_t cc_plane_deflate(cc_plane_coder *c, const unsigned char *in, size_t n, size_t plane,
                        size_t used, size_t period, unsigned char *out, size_t out_size)
{
    if (n == 0 || n > c->max_bytes || n > 65536 || plane == 0 || n % plane != 0 ||
        n / plane > MAX_PLANES || used > plane)
        return 0;
    /* The segments to code, in order: a plane of noise is stored up to its
     * used bytes, and the zeros past them join the coded bytes. */
    size_t planes = n / plane, n_seg = 0, seg_end[2 * MAX_PLANES];
    int seg_noise[2 * MAX_PLANES];
    for (size_t j = 0; j < planes; j++) {
        size_t from = j * plane;
        int noise = used > NOISE_SAMPLE && is_noise(c, in + from, used, period);
        size_t ends[2] = {from + (noise ? used : plane), from + plane};
        int kinds[2] = {noise, 0};
        for (int k = 0; k < 2; k++) {
            if (k == 1 && ends[1] == ends[0]) break;
            if (n_seg > 0 && seg_noise[n_seg - 1] == kinds[k])
                seg_end[n_seg - 1] = ends[k];
            else {
                seg_end[n_seg] = ends[k];
                seg_noise[n_seg++] = kinds[k];
            }
        }
    }
    bits b = {.out = out, .size = out_size};
    if (out_size < 6) return 0;
    put(&b, 0x78, 8); /* deflate, 32 KiB window */
    put(&b, 0x01, 8); /* fastest, no dictionary: (0x78 * 256 + 0x01) % 31 == 0 */
    block_code bc;
    for (size_t s = 0, from = 0; s < n_seg; from = seg_end[s++]) {
        const unsigned char *p = in + from;
        size_t m = seg_end[s] - from;
        int final = s + 1 == n_seg;
        if (seg_noise[s]) {
            put_stored(&b, p, m, final);
        } else {
            memset(&bc, 0, sizeof bc);
            size_t n_sym = find_matches(c, in, from, seg_end[s], period, &bc);
            uint64_t dynamic = make_codes(&bc);
            uint64_t stored = 8 * ((uint64_t)m + 5 * (m / MAX_STORED + 1)) + 10;
            if (dynamic < stored)
                put_block(&b, c, &bc, in, n_sym, final);
            else
                put_stored(&b, p, m, final);
        }
    }
    align(&b);
    uint32_t adler = libdeflate_adler32(1, in, n);
    if (b.overflow || b.size - b.at < 4) return 0;
    for (int i = 3; i >= 0; i--)
        out[b.at++] = (unsigned char)(adler >> (8 * i));
    return b.at;
}
