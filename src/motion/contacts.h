/* Foot-contact preprocessing (METHOD.md section 4): per-frame contact flags per foot, from the
 * height and speed of the foot (ankle) and toe joints, with hysteresis. */
#ifndef RC_MOTION_CONTACTS_H
#define RC_MOTION_CONTACTS_H

#include "motion/bvh.h"

typedef struct rc_contact_params {
    float height_on;  /* m above the point's resting height to start a contact */
    float height_off; /* m above it to end one */
    float speed_on;   /* m/s below which a low point starts a contact */
    float speed_off;  /* m/s above which a contact ends */
    int32_t min_frames; /* contact and gap runs shorter than this are merged away */
} rc_contact_params;

/* Fills clip->contacts (allocating it). points[foot][0] is the ankle joint, points[foot][1] the toe
 * joint or -1. Frames before first_frame (a reference frame) copy the flags of first_frame.
 * Returns RC_OK or RC_ERR_OUT_OF_MEMORY. */
int32_t rc_contacts_detect(rc_clip* clip, const int32_t points[2][2], int32_t first_frame,
                           const rc_contact_params* params);

/* 1 if frame 0 looks like the cgspeed T-pose reference: every rotation an integer number of
 * degrees, while frame 1 has fractional ones. */
int32_t rc_clip_has_reference_frame(const rc_clip* clip);

#endif
