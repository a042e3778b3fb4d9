/* Forward kinematics from a pose (src/character/character.c): rc_character_pose_to_bodies keeps
 * what each joint's rotation gave and works out again only the joints whose rotation, or whose
 * parent's, changed; rc_character_pose_to_chain works out one chain (the leg IK's). Both must give
 * the bits a fresh, whole computation gives: over a sequence of poses that change everything,
 * only the root's position, only a leg (as the leg IK does), only an arm, only the root's
 * rotation, with unnormalised and zero quaternions among them. */
#include <ode/ode.h>

#include "character/character.h"
#include "math/pose_math.h"
#include "test_util.h"
#include "world/world.h"

static unsigned g_seed = 777;
static float uniform(float lo, float hi)
{
    g_seed = g_seed * 1103515245u + 12345u;
    return lo + (hi - lo) * (float)((g_seed >> 8) & 0xffff) / 65535.0f;
}

static void random_quat(float q[4], float scale)
{
    for (int k = 0; k < 4; ++k) q[k] = uniform(-1.0f, 1.0f) * scale;
    q[3] += 1.5f * scale; /* mostly near the identity, as a pose's joints are */
}

/* what a fresh computation gives: the cache emptied first */
static void fresh(rc_character* c, const rc_pose* p, rc_transform out[RC_BODY_COUNT])
{
    c->p2b.valid = 0;
    rc_character_pose_to_bodies(c, p, out);
}

static int same_bits(const rc_transform* a, const rc_transform* b)
{
    return memcmp(a->position, b->position, sizeof a->position) == 0 && memcmp(a->rotation, b->rotation, sizeof a->rotation) == 0;
}

int main(void)
{
    rc_world_def wd = rc_default_world_def();
    rc_world_id w;
    CHECK_OK(rc_world_create(&wd, &w));
    rc_character_def cd = rc_default_character_def();
    rc_character_id id, id2;
    CHECK_OK(rc_character_create(w, &cd, &id));
    cd.position[0] = 5.0f;
    CHECK_OK(rc_character_create(w, &cd, &id2));
    rc_character* c = rc_character_lookup(id);
    rc_character* ref = rc_character_lookup(id2);
    CHECK(c != NULL && ref != NULL);
    if (!c || !ref) return test_finish("test_fk_cache");

    static const int32_t leg_joints[2][3] = {{RC_JOINT_L_HIP, RC_JOINT_L_KNEE, RC_JOINT_L_ANKLE},
                                             {RC_JOINT_R_HIP, RC_JOINT_R_KNEE, RC_JOINT_R_ANKLE}};
    static const int32_t tips[] = {RC_BODY_L_FOOT, RC_BODY_R_FOOT, RC_BODY_HEAD, RC_BODY_L_FOREARM, RC_BODY_R_FOREARM,
                                   RC_BODY_L_SHIN, RC_BODY_PELVIS};
    rc_pose p;
    CHECK_OK(rc_character_get_pose(id, &p));
    int mismatched = 0, chain_mismatched = 0, steps = 0, kinds[6] = {0};
    for (int step = 0; step < 3000; ++step) {
        int kind = step < 6 ? step : (int)uniform(0.0f, 5.999f);
        kinds[kind]++;
        switch (kind) {
        case 0: /* everything */
            random_quat(p.root_rotation, 1.0f);
            for (int j = 0; j < RC_JOINT_COUNT; ++j) random_quat(p.joint_rotations[j], 0.5f);
            for (int k = 0; k < 3; ++k) p.root_position[k] = uniform(-3.0f, 3.0f);
            break;
        case 1: /* only the root's position (a crowd carried along) */
            p.root_position[(int)uniform(0.0f, 2.999f)] += uniform(-0.1f, 0.1f);
            break;
        case 2: { /* one leg (the leg IK) */
            int leg = (int)uniform(0.0f, 1.999f);
            for (int k = 0; k < 3; ++k) random_quat(p.joint_rotations[leg_joints[leg][k]], 0.5f);
            break;
        }
        case 3: /* one joint anywhere, sometimes a zero quaternion (taken as the identity) */
        {
            int j = (int)uniform(0.0f, (float)RC_JOINT_COUNT - 0.001f);
            if (uniform(0.0f, 1.0f) < 0.1f) memset(p.joint_rotations[j], 0, sizeof p.joint_rotations[j]);
            else random_quat(p.joint_rotations[j], uniform(0.1f, 3.0f)); /* unnormalised */
            break;
        }
        case 4: /* only the root's rotation */
            random_quat(p.root_rotation, uniform(0.2f, 2.0f));
            break;
        default: /* nothing at all */
            break;
        }
        rc_transform got[RC_BODY_COUNT], want[RC_BODY_COUNT];
        rc_character_pose_to_bodies(c, &p, got);
        fresh(ref, &p, want);
        for (int b = 0; b < RC_BODY_COUNT; ++b) mismatched += !same_bits(&got[b], &want[b]);
        /* a chain, with whatever the cache holds */
        int32_t tip = tips[step % (int)(sizeof tips / sizeof tips[0])];
        rc_transform chain[RC_BODY_COUNT];
        memset(chain, 0, sizeof chain);
        rc_character_pose_to_chain(c, &p, tip, chain);
        for (int32_t b = tip; b >= 0;) {
            chain_mismatched += !same_bits(&chain[b], &want[b]);
            int32_t up = -1;
            for (int32_t j = 0; j < RC_JOINT_COUNT && up < 0; ++j)
                if (c->desc.joints[j].child == b) up = c->desc.joints[j].parent;
            b = up;
        }
        steps++;
    }
    CHECK_MSG(mismatched == 0, "%d body transforms differ from a fresh computation over %d poses", mismatched, steps);
    CHECK_MSG(chain_mismatched == 0, "%d chain transforms differ from the whole computation", chain_mismatched);
    for (int k = 0; k < 6; ++k) CHECK_MSG(kinds[k] > 100 || k == 5, "change kind %d tried %d times", k, kinds[k]);
    printf("fk cache: %d poses (changes: all %d, root position %d, leg %d, one joint %d, root rotation %d, none %d), %d and %d "
           "mismatches\n",
           steps, kinds[0], kinds[1], kinds[2], kinds[3], kinds[4], kinds[5], mismatched, chain_mismatched);
    rc_world_destroy(w);
    return test_finish("test_fk_cache");
}
