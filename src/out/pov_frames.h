/* frames.inc (--frames): one file to include instead of NAME.inc that
 * picks a frame of the aging by clock and declares NAME.inc's names for
 * it, each frame's outputs in DIR/frames/KKKK/. */
#ifndef PEEL_POV_FRAMES_H
#define PEEL_POV_FRAMES_H

#include <stddef.h>

#include "scene/scene.h"
#include "io/writer.h"

typedef struct PeelPovFrames {
    const PeelScene *scene;
    int frames; /* at least 1 */
} PeelPovFrames;

/* The names' prefix of frame f (0-based) of frames: NAME_fKKKK (K = f +
 * 1), the last frame the scene's NAME (its outputs are byte for byte the
 * normal ones). */
void peel_pov_frame_prefix(const char *name, int f, int frames, char *buf, size_t n);
/* A PeelWriteFn (writer.h) of a const PeelPovFrames *: frames.inc. */
int peel_pov_write_frames(PeelWriter *w, const void *frames, PeelError *err);

#endif
