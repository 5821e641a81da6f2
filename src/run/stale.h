/* The frames of an earlier run that a run's commit removes (stale.c). */
#ifndef PEEL_STALE_H
#define PEEL_STALE_H

#include "io/outputs.h"

/* The frames in dir that are not this run's: its commit removes them with
 * the rest (all or none). Frame folders DIR/frames/NNNN past the run's
 * frames (all of them without --frames) lose their files of peel's naming
 * and then, if that empties them, themselves (DIR/frames too, without
 * --frames); in the run's own frame folders such files that are not its
 * outputs go (another scene's, a layer no longer there); a frames.inc
 * peel wrote goes when the run has no frames. A user's other files stay.
 * Adds the removals to outs (undone if its commit fails); 0, or -1 with a
 * message (no memory). */
int peel_stale_frames_remove(PeelOutputs *outs, const char *dir, int frames, PeelError *err);

#endif
