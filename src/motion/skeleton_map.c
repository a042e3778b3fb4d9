#include "motion/skeleton_map.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "character/humanoid.h"

/* Candidate names per slot, first found wins; NULL ends a list. */
typedef struct convention {
    int32_t id;
    const char* name;
    const char* slots[RC_SLOT_COUNT][3];
    const char* hints[4]; /* names that only this convention uses: break ties */
} convention;

static const convention k_conventions[] = {
    {RC_CONV_CMU,
     "CMU",
     {{"Hips"}, {"Spine"}, {"Spine1"}, {"Head"}, {"LeftArm"}, {"LeftForeArm"}, {"RightArm"}, {"RightForeArm"},
      {"LeftUpLeg"}, {"LeftLeg"}, {"LeftFoot"}, {"RightUpLeg"}, {"RightLeg"}, {"RightFoot"},
      {"LeftHand"}, {"RightHand"}, {"LeftToeBase"}, {"RightToeBase"}, {"Neck"}},
     {"LowerBack", "Neck1", "LHipJoint", "RHipJoint"}},
    {RC_CONV_MIXAMO,
     "Mixamo",
     {{"Hips"}, {"Spine1", "Spine"}, {"Spine2", "Spine1"}, {"Head"}, {"LeftArm"}, {"LeftForeArm"}, {"RightArm"},
      {"RightForeArm"}, {"LeftUpLeg"}, {"LeftLeg"}, {"LeftFoot"}, {"RightUpLeg"}, {"RightLeg"}, {"RightFoot"},
      {"LeftHand"}, {"RightHand"}, {"LeftToeBase"}, {"RightToeBase"}, {"Neck"}},
     {"Spine2", "HeadTop_End", "LeftToe_End", "LeftHandIndex1"}},
    {RC_CONV_UNITY,
     "Unity",
     {{"Hips"}, {"Chest", "Spine"}, {"UpperChest", "Chest"}, {"Head"}, {"LeftUpperArm"}, {"LeftLowerArm"}, {"RightUpperArm"},
      {"RightLowerArm"}, {"LeftUpperLeg"}, {"LeftLowerLeg"}, {"LeftFoot"}, {"RightUpperLeg"}, {"RightLowerLeg"},
      {"RightFoot"}, {"LeftHand"}, {"RightHand"}, {"LeftToes"}, {"RightToes"}, {"Neck"}},
     {"LeftUpperArm", "LeftLowerLeg", "UpperChest", "Chest"}},
};

/* The name without a namespace ("mixamorig:Hips" -> "Hips", "mixamorig_Hips" -> "Hips"). */
static const char* base_name(const char* s)
{
    const char* c = strrchr(s, ':');
    if (c) return c + 1;
    if (strncmp(s, "mixamorig_", 10) == 0) return s + 10;
    return s;
}

static int equal_nocase(const char* a, const char* b)
{
    for (; *a && *b; ++a, ++b)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
    return *a == *b;
}

int32_t rc_skeleton_find_joint(const rc_clip* clip, const char* name)
{
    for (int32_t i = 0; i < clip->joint_count; ++i)
        if (strcmp(clip->joints[i].name, name) == 0) return i;
    const char* want = base_name(name);
    for (int32_t i = 0; i < clip->joint_count; ++i)
        if (equal_nocase(base_name(clip->joints[i].name), want)) return i;
    return -1;
}

static int fill(const rc_clip* clip, const convention* c, rc_skeleton_map* m)
{
    int found = 0;
    m->convention = c->id;
    for (int s = 0; s < RC_SLOT_COUNT; ++s) m->joint[s] = -1;
    /* The chest before the abdomen: each takes its first candidate not already taken, so a spine
     * with fewer segments shifts the abdomen down instead of mapping both to one joint. */
    static const int order[RC_SLOT_COUNT] = {0, 2, 1, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18};
    for (int i = 0; i < RC_SLOT_COUNT; ++i) {
        int s = order[i];
        for (int k = 0; k < 3 && c->slots[s][k] && m->joint[s] < 0; ++k) {
            int32_t j = rc_skeleton_find_joint(clip, c->slots[s][k]);
            for (int o = 0; o < RC_SLOT_COUNT && j >= 0; ++o)
                if (m->joint[o] == j) j = -1;
            m->joint[s] = j;
        }
        if (m->joint[s] >= 0 && s < RC_BODY_COUNT) found++;
    }
    return found;
}

void rc_skeleton_map_detect(const rc_clip* clip, rc_skeleton_map* map)
{
    int best = -1, best_score = -1;
    for (int c = 0; c < (int)(sizeof k_conventions / sizeof k_conventions[0]); ++c) {
        rc_skeleton_map m;
        int score = 10 * fill(clip, &k_conventions[c], &m);
        for (int h = 0; h < 4; ++h)
            if (k_conventions[c].hints[h] && rc_skeleton_find_joint(clip, k_conventions[c].hints[h]) >= 0) score++;
        if (score > best_score) best_score = score, best = c;
    }
    fill(clip, &k_conventions[best], map);
    if (best_score < 10 * 3) map->convention = RC_CONV_UNKNOWN; /* a few name hits is no convention */
}

int rc_skeleton_is_descendant(const rc_clip* clip, int32_t a, int32_t b)
{
    for (int32_t j = a; j >= 0; j = clip->joints[j].parent)
        if (j == b) return 1;
    return 0;
}

int rc_skeleton_map_check(const rc_clip* clip, const rc_skeleton_map* map, char* why, int why_size)
{
    for (int b = 0; b < RC_BODY_COUNT; ++b) {
        int32_t j = map->joint[b];
        if (j < 0) {
            snprintf(why, (size_t)why_size, "no source joint for ragdoll body '%s'; set one with rc_motion_map_body",
                     rc_body_names[b]);
            return 0;
        }
        for (int o = 0; o < b; ++o)
            if (map->joint[o] == j) {
                snprintf(why, (size_t)why_size, "bodies '%s' and '%s' both map to joint '%s'", rc_body_names[o],
                         rc_body_names[b], clip->joints[j].name);
                return 0;
            }
        int32_t pb = rc_body_parents[b];
        if (pb >= 0 && !rc_skeleton_is_descendant(clip, j, map->joint[pb])) {
            snprintf(why, (size_t)why_size, "joint '%s' (body '%s') is not below joint '%s' (its parent body '%s')",
                     clip->joints[j].name, rc_body_names[b], clip->joints[map->joint[pb]].name, rc_body_names[pb]);
            return 0;
        }
    }
    return 1;
}
