/* Minimal PNG writer (8-bit RGBA or RGB), no libpng. Uses zlib when
 * CONF_HAVE_ZLIB is defined, otherwise stored (uncompressed) deflate blocks. */
#ifndef CONF_PNG_WRITE_H
#define CONF_PNG_WRITE_H
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
/* rows: top row first, `stride` bytes apart; channels 3 or 4. Returns 0 on success. */
int conf_png_write(const char *path, int width, int height, int channels,
                   const unsigned char *rows, size_t stride);
#ifdef __cplusplus
}
#endif
#endif
