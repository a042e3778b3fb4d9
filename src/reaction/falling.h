/* Protective arms (issue 16): once a fall is certain, the arms reach toward where the body will
 * land (down and along the way it falls, elbows a little bent, hands ahead of the head), the neck
 * holds the head away from that side and the legs fold; those joints keep some tone while the
 * rest of the ragdoll goes limp. When a hand is down the elbows yield for a moment (their drives
 * damp the landing); then, or when the head is down, or after RC_BRACE_TIME, all goes limp.
 * rc_params.protective_arms turns it off. */
#ifndef RC_REACTION_FALLING_H
#define RC_REACTION_FALLING_H

#include <stdint.h>

typedef struct rc_character rc_character;

typedef struct rc_fall_state {
    float dir[3];     /* horizontal direction of the fall (unit, world) */
    float time;       /* since the fall began (s) */
    int32_t bracing;  /* 1 while the arms reach */
    float landed_at;  /* when a forearm first touched the ground (s since the fall); -1 before */
} rc_fall_state;

/* The fall begins (phase just set to FALLEN): which way, and the arms' tone; brace 0 (the engine
 * asked for a limp ragdoll) leaves it limp. */
void rc_falling_begin(rc_character* c, int brace);
/* Every substep while FALLEN, before the drives: the arms' and the neck's targets. */
void rc_falling_apply(rc_character* c, float h);

#endif
