/* The plain C interface of envlight's OpenImageIO module (envlight_oiio.cpp, built as a
 * shared MODULE). envlight::core dlopen()s it only when a file that is not OpenEXR is read
 * or written (core/src/oiio_module.cpp), so a process that touches only EXR never loads
 * OpenImageIO and its few hundred libraries (docs/design.md, "Image I/O and start-up").
 * Only C types cross the boundary; every function catches its own exceptions and reports a
 * failure as a non-zero return with a message in the caller's buffer. */
#ifndef ENVLIGHT_OIIO_ABI_H
#define ENVLIGHT_OIIO_ABI_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped whenever a signature or struct below changes; the loader refuses a mismatch. */
#define ENVLIGHT_OIIO_ABI_VERSION 1

/* What an opened image's header says (subimage 0, MIP level 0). */
typedef struct EnvlightOiioHeader {
  int width;
  int height;
  int depth; /* > 1 for volume images */
  int channels;
  int bitsPerSample;   /* of the file's pixel type */
  int isSmallInteger;  /* 8- or 16-bit unsigned integer samples */
  int isLinear;        /* oiio:ColorSpace names a scene-linear space */
  int envmap;          /* 0 none, 1 lat-long, 2 cube ("textureformat") */
  char formatName[32]; /* e.g. "hdr", "png" */
} EnvlightOiioHeader;

typedef struct EnvlightOiioInput EnvlightOiioInput; /* opaque */

/* The signatures, as types for dlsym, and the symbol names the loader looks up. */
typedef int (*EnvlightOiioAbiVersionFn)(void);
/* The OpenImageIO version the module was built against, e.g. "2.4.7". */
typedef const char* (*EnvlightOiioVersionFn)(void);
/* Opens `path` and fills `header`; NULL on failure (the reason in `error`). */
typedef EnvlightOiioInput* (*EnvlightOiioOpenFn)(const char* path, EnvlightOiioHeader* header,
                                                 char* error, size_t errorSize);
/* Decodes the first `channels` channels (1 or 3) as float into `pixels`, which holds
 * width * height * channels floats. 0 on success. */
typedef int (*EnvlightOiioReadFn)(EnvlightOiioInput* input, int channels, float* pixels,
                                  char* error, size_t errorSize);
typedef void (*EnvlightOiioCloseFn)(EnvlightOiioInput* input);
/* Writes interleaved RGB floats to `path` in the format its extension names, with 8-bit
 * (`storageBits` 8) or half (16) samples. 0 on success, 1 when no format has that
 * extension, 2 for any other failure. */
typedef int (*EnvlightOiioWriteFn)(const char* path, int width, int height, int storageBits,
                                   const float* rgb, char* error, size_t errorSize);

#define ENVLIGHT_OIIO_SYMBOLS(X)                         \
  X(EnvlightOiioAbiVersionFn, envlight_oiio_abi_version) \
  X(EnvlightOiioVersionFn, envlight_oiio_version)        \
  X(EnvlightOiioOpenFn, envlight_oiio_open)              \
  X(EnvlightOiioReadFn, envlight_oiio_read)              \
  X(EnvlightOiioCloseFn, envlight_oiio_close)            \
  X(EnvlightOiioWriteFn, envlight_oiio_write)

#ifdef __cplusplus
}
#endif

#endif
