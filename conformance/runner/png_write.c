#include "png_write.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef CONF_HAVE_ZLIB
#include <zlib.h>
#endif

static uint32_t crc_table[256];
static int crc_ready;

static uint32_t crc_update(uint32_t crc, const unsigned char *p, size_t n)
{
    if (!crc_ready) {
        for (uint32_t i = 0; i < 256; ++i) {
            uint32_t c = i;
            for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            crc_table[i] = c;
        }
        crc_ready = 1;
    }
    for (size_t i = 0; i < n; ++i) crc = crc_table[(crc ^ p[i]) & 0xffu] ^ (crc >> 8);
    return crc;
}

static void put32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24); p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8); p[3] = (unsigned char)v;
}

static int chunk(FILE *f, const char *type, const unsigned char *data, size_t n)
{
    unsigned char hdr[8];
    put32(hdr, (uint32_t)n);
    memcpy(hdr + 4, type, 4);
    uint32_t crc = crc_update(0xffffffffu, hdr + 4, 4);
    crc = crc_update(crc, data, n) ^ 0xffffffffu;
    unsigned char tail[4];
    put32(tail, crc);
    return fwrite(hdr, 1, 8, f) == 8 && (n == 0 || fwrite(data, 1, n, f) == n) &&
                   fwrite(tail, 1, 4, f) == 4
               ? 0 : -1;
}

int conf_png_write(const char *path, int width, int height, int channels,
                   const unsigned char *rows, size_t stride)
{
    if (width <= 0 || height <= 0 || (channels != 3 && channels != 4)) return -1;
    size_t rowbytes = (size_t)width * (size_t)channels;
    size_t rawlen = (rowbytes + 1) * (size_t)height;
    unsigned char *raw = (unsigned char *)malloc(rawlen);
    if (!raw) return -1;
    for (int y = 0; y < height; ++y) {
        unsigned char *d = raw + (size_t)y * (rowbytes + 1);
        d[0] = 0; /* filter: none */
        memcpy(d + 1, rows + (size_t)y * stride, rowbytes);
    }
    unsigned char *z = NULL;
    size_t zlen = 0;
#ifdef CONF_HAVE_ZLIB
    uLongf bound = compressBound((uLong)rawlen);
    z = (unsigned char *)malloc(bound);
    if (!z || compress2(z, &bound, raw, (uLong)rawlen, 6) != Z_OK) { free(raw); free(z); return -1; }
    zlen = bound;
#else
    /* zlib stream of stored blocks */
    size_t nblocks = rawlen / 65535 + 1;
    z = (unsigned char *)malloc(2 + rawlen + nblocks * 5 + 4);
    if (!z) { free(raw); return -1; }
    z[zlen++] = 0x78; z[zlen++] = 0x01;
    size_t off = 0;
    uint32_t a = 1, b = 0;
    for (size_t i = 0; i < rawlen; ++i) { a = (a + raw[i]) % 65521u; b = (b + a) % 65521u; }
    do {
        size_t n = rawlen - off > 65535 ? 65535 : rawlen - off;
        z[zlen++] = (unsigned char)(off + n == rawlen ? 1 : 0);
        z[zlen++] = (unsigned char)(n & 0xff); z[zlen++] = (unsigned char)(n >> 8);
        z[zlen++] = (unsigned char)(~n & 0xff); z[zlen++] = (unsigned char)((~n >> 8) & 0xff);
        memcpy(z + zlen, raw + off, n);
        zlen += n; off += n;
    } while (off < rawlen);
    put32(z + zlen, (b << 16) | a);
    zlen += 4;
#endif
    free(raw);
    FILE *f = fopen(path, "wb");
    if (!f) { free(z); return -1; }
    static const unsigned char sig[8] = { 137, 80, 78, 71, 13, 10, 26, 10 };
    unsigned char ihdr[13];
    put32(ihdr, (uint32_t)width);
    put32(ihdr + 4, (uint32_t)height);
    ihdr[8] = 8;                              /* bit depth */
    ihdr[9] = (unsigned char)(channels == 4 ? 6 : 2); /* RGBA / RGB */
    ihdr[10] = 0; ihdr[11] = 0; ihdr[12] = 0;
    int ok = fwrite(sig, 1, 8, f) == 8 && chunk(f, "IHDR", ihdr, 13) == 0 &&
             chunk(f, "IDAT", z, zlen) == 0 && chunk(f, "IEND", NULL, 0) == 0;
    free(z);
    if (fclose(f) != 0) ok = 0;
    return ok ? 0 : -1;
}
