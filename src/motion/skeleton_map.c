#include "motion/skeleton_map.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "character/humanoid.h"
#include "motion/clip.h"

#define CANDIDATES 4

/* Candidate names per slot, first found wins; NULL ends a list. */
typedef struct convention {
    int32_t id;
    const char* name;
    const char* slots[RC_SLOT_COUNT][CANDIDATES];
    const char* hints[4]; /* names that only this convention uses: break ties */
} convention;

/* Slot order: pelvis, abdomen, chest, head, l upper arm, l forearm, r upper arm, r forearm,
 * l thigh, l shin, l foot, r thigh, r shin, r foot, l hand, r hand, l toe, r toe, neck. Names with
 * spaces are read with '_' ("Bip01 L Thigh" is "Bip01_L_Thigh"). */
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
     {"LeftUpperArm", "LeftLowerLeg", "UpperChest", NULL}},
    /* 3ds Max Biped ("Bip01 L Thigh") and the Biovision-style names of many BVH exports (Hips,
     * LeftHip, LeftKnee, LeftAnkle, Chest, LeftCollar, LeftShoulder = the upper arm, LeftElbow) */
    {RC_CONV_BIPED,
     "Biped",
     {{"Hips", "Bip01_Pelvis", "Pelvis"}, {"Chest", "Bip01_Spine", "Spine"}, {"Chest2", "Bip01_Spine2", "Bip01_Spine1", "Chest"},
      {"Head", "Bip01_Head"}, {"LeftShoulder", "Bip01_L_UpperArm"}, {"LeftElbow", "Bip01_L_Forearm"},
      {"RightShoulder", "Bip01_R_UpperArm"}, {"RightElbow", "Bip01_R_Forearm"}, {"LeftHip", "Bip01_L_Thigh"},
      {"LeftKnee", "Bip01_L_Calf"}, {"LeftAnkle", "Bip01_L_Foot"}, {"RightHip", "Bip01_R_Thigh"}, {"RightKnee", "Bip01_R_Calf"},
      {"RightAnkle", "Bip01_R_Foot"}, {"LeftWrist", "Bip01_L_Hand"}, {"RightWrist", "Bip01_R_Hand"},
      {"LeftToe", "Bip01_L_Toe0", "LeftToeBase"}, {"RightToe", "Bip01_R_Toe0", "RightToeBase"}, {"Neck", "Bip01_Neck"}},
     {"LeftCollar", "LeftElbow", "LeftKnee", "Bip01_L_Thigh"}},
    /* the Unreal Engine mannequin */
    {RC_CONV_UNREAL,
     "Unreal",
     {{"pelvis"}, {"spine_02", "spine_01"}, {"spine_03", "spine_02"}, {"head"}, {"upperarm_l"}, {"lowerarm_l"}, {"upperarm_r"},
      {"lowerarm_r"}, {"thigh_l"}, {"calf_l"}, {"foot_l"}, {"thigh_r"}, {"calf_r"}, {"foot_r"}, {"hand_l"}, {"hand_r"},
      {"ball_l"}, {"ball_r"}, {"neck_01"}},
     {"clavicle_l", "spine_03", "calf_l", "ball_l"}},
};
#define N_CONVENTIONS ((int)(sizeof k_conventions / sizeof k_conventions[0]))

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
        for (int k = 0; k < CANDIDATES && c->slots[s][k] && m->joint[s] < 0; ++k) {
            int32_t j = rc_skeleton_find_joint(clip, c->slots[s][k]);
            for (int o = 0; o < RC_SLOT_COUNT && j >= 0; ++o)
                if (m->joint[o] == j) j = -1;
            m->joint[s] = j;
        }
        if (m->joint[s] >= 0 && s < RC_BODY_COUNT) found++;
    }
    /* a rig with one spine joint (hips, chest, neck): abdomen and chest follow it together */
    if (m->joint[RC_BODY_ABDOMEN] < 0 && m->joint[RC_BODY_CHEST] >= 0 &&
        clip->joints[m->joint[RC_BODY_CHEST]].parent == m->joint[RC_BODY_PELVIS]) {
        m->joint[RC_BODY_ABDOMEN] = m->joint[RC_BODY_CHEST];
        found++;
    }
    return found;
}

/* ---------------------------------------------------------------------------------------------
 * The guess: for a rig no convention names, the words in its joint names ("thigh", "calf",
 * "upper", "arm", "l", "right", ...) and its hierarchy. Each limb is found from its end up: the
 * foot, then its nearest ancestors that are named as shin and thigh (else its parents), and the
 * same for the hand; the chest is where the two arms meet, the pelvis where the two legs meet.
 * A rig whose names give no side is sided by its bind pose (left is +X of its facing frame).
 * ------------------------------------------------------------------------------------------- */

enum { W_THIGH = 1, W_SHIN = 2, W_FOOT = 4, W_TOE = 8, W_UPPERARM = 16, W_FOREARM = 32, W_HAND = 64, W_CLAVICLE = 128,
       W_HEAD = 256, W_NECK = 512, W_FINGER = 1024, W_END = 2048, W_TWIST = 4096 };

typedef struct joint_words {
    int side;   /* +1 left, -1 right, 0 none */
    int parts;  /* W_* */
} joint_words;

static int is_word(const char* w, const char* const* list)
{
    for (; *list; ++list)
        if (strcmp(w, *list) == 0) return 1;
    return 0;
}

/* Splits a name into lower-case words at separators, case changes and digits. */
static int split_words(const char* name, char words[12][24])
{
    int n = 0, len = 0;
    char prev = 0;
    for (const char* p = base_name(name);; ++p) {
        char c = *p;
        int boundary = !c || !isalnum((unsigned char)c) || (isupper((unsigned char)c) && islower((unsigned char)prev)) ||
                       (isdigit((unsigned char)c) != isdigit((unsigned char)prev) && prev);
        if (boundary && len > 0) {
            words[n][len] = '\0';
            if (++n == 12) return n;
            len = 0;
        }
        if (!c) break;
        if (isalnum((unsigned char)c) && len < 23) words[n][len++] = (char)tolower((unsigned char)c);
        prev = c;
    }
    return n;
}

static joint_words classify(const char* name)
{
    static const char* lefts[] = {"left", "l", "lt", "lft", NULL};
    static const char* rights[] = {"right", "r", "rt", "rgt", NULL};
    static const char* thigh[] = {"thigh", "upleg", "upperleg", "femur", "uleg", NULL};
    static const char* shin[] = {"calf", "knee", "shin", "lowleg", "lowerleg", "tibia", "lleg", "crus", NULL};
    static const char* foot[] = {"foot", "ankle", NULL};
    static const char* toe[] = {"toe", "toes", "toebase", "ball", NULL};
    static const char* uarm[] = {"upperarm", "uparm", "humerus", "uarm", NULL};
    static const char* farm[] = {"forearm", "lowerarm", "lowarm", "elbow", "radius", "larm", NULL};
    static const char* hand[] = {"hand", "wrist", NULL};
    static const char* clav[] = {"clavicle", "collar", "clav", "scapula", NULL};
    static const char* finger[] = {"finger", "thumb", "index", "middle", "ring", "pinky", "little", "carpal", NULL};
    static const char* end[] = {"end", "top", "nub", "tip", "site", NULL};
    static const char* twist[] = {"twist", "roll", "share", NULL};
    static const char* ups[] = {"up", "upper", NULL};
    static const char* lows[] = {"low", "lower", "fore", NULL};
    char w[12][24];
    int n = split_words(name, w);
    joint_words jw = {0, 0};
    /* "LeftUpLeg" splits into left, up, leg; "arm_lower_left" into arm, lower, left */
    int up = 0, low = 0;
    for (int i = 0; i < n; ++i) up |= is_word(w[i], ups), low |= is_word(w[i], lows);
    for (int i = 0; i < n; ++i) {
        const char* s = w[i];
        if (is_word(s, lefts)) jw.side = 1;
        else if (is_word(s, rights)) jw.side = -1;
        if (is_word(s, thigh) || (strcmp(s, "leg") == 0 && up)) jw.parts |= W_THIGH;
        else if (is_word(s, shin) || (strcmp(s, "leg") == 0 && !up)) jw.parts |= W_SHIN;
        if (is_word(s, foot)) jw.parts |= W_FOOT;
        if (is_word(s, toe)) jw.parts |= W_TOE;
        if (is_word(s, uarm) || (strcmp(s, "arm") == 0 && !low)) jw.parts |= W_UPPERARM;
        if (is_word(s, farm) || (strcmp(s, "arm") == 0 && low)) jw.parts |= W_FOREARM;
        if (is_word(s, hand)) jw.parts |= W_HAND;
        if (is_word(s, clav)) jw.parts |= W_CLAVICLE;
        if (strcmp(s, "head") == 0) jw.parts |= W_HEAD;
        if (strcmp(s, "neck") == 0) jw.parts |= W_NECK;
        if (is_word(s, finger)) jw.parts |= W_FINGER;
        if (is_word(s, end)) jw.parts |= W_END;
        if (is_word(s, twist)) jw.parts |= W_TWIST;
        /* a side glued to the part: "lthigh", "rhand" */
        if ((s[0] == 'l' || s[0] == 'r') && s[1]) {
            const char* rest = s + 1;
            int part = is_word(rest, thigh) ? W_THIGH : is_word(rest, shin) ? W_SHIN : is_word(rest, foot) ? W_FOOT
                     : is_word(rest, hand) ? W_HAND : is_word(rest, farm) ? W_FOREARM : is_word(rest, uarm) ? W_UPPERARM
                     : is_word(rest, toe) ? W_TOE : 0;
            if (part) jw.parts |= part, jw.side = s[0] == 'l' ? 1 : -1;
        }
    }
    return jw;
}

static int depth_of(const rc_clip* clip, int32_t j)
{
    int d = 0;
    while (j >= 0) j = clip->joints[j].parent, d++;
    return d;
}

/* The nearest ancestor of j (not j) with a word of `parts`, above `stop` (exclusive); -1 if none. */
static int32_t named_ancestor(const rc_clip* clip, const joint_words* jw, int32_t j, int parts, int32_t stop)
{
    for (int32_t a = clip->joints[j].parent; a >= 0 && a != stop; a = clip->joints[a].parent)
        if ((jw[a].parts & parts) && !(jw[a].parts & W_TWIST)) return a;
    return -1;
}

static int32_t common_ancestor(const rc_clip* clip, int32_t a, int32_t b)
{
    int da = depth_of(clip, a), db = depth_of(clip, b);
    while (da > db) a = clip->joints[a].parent, da--;
    while (db > da) b = clip->joints[b].parent, db--;
    while (a != b && a >= 0 && b >= 0) a = clip->joints[a].parent, b = clip->joints[b].parent;
    return a;
}

/* The limb's end for a side: the highest joint named as it (the wrist, not a finger). */
static int32_t limb_end(const rc_clip* clip, const joint_words* jw, int side, int part)
{
    int32_t best = -1;
    for (int32_t j = 0; j < clip->joint_count; ++j) {
        if (!(jw[j].parts & part) || (jw[j].parts & (W_FINGER | W_END | W_TWIST))) continue;
        if (side && jw[j].side != side) continue;
        if (part == W_FOOT && (jw[j].parts & W_TOE)) continue;
        if (best < 0 || depth_of(clip, j) < depth_of(clip, best)) best = j;
    }
    return best;
}

static int guess(const rc_clip* clip, rc_skeleton_map* m)
{
    joint_words* jw = (joint_words*)calloc((size_t)clip->joint_count, sizeof *jw);
    float(*wp)[3] = (float(*)[3])malloc((size_t)clip->joint_count * sizeof *wp);
    int ok = 0;
    if (!jw || !wp) goto done;
    for (int32_t j = 0; j < clip->joint_count; ++j) jw[j] = classify(clip->joints[j].name);
    rc_clip_bind_positions(clip, wp);
    for (int s = 0; s < RC_SLOT_COUNT; ++s) m->joint[s] = -1;
    m->convention = RC_CONV_GUESSED;
    int32_t foot[2], hand[2];
    for (int k = 0; k < 2; ++k) {
        foot[k] = limb_end(clip, jw, k == 0 ? 1 : -1, W_FOOT);
        hand[k] = limb_end(clip, jw, k == 0 ? 1 : -1, W_HAND);
    }
    if (foot[0] < 0 || foot[1] < 0 || foot[0] == foot[1]) { /* no sides in the names: two feet, sided by the pose */
        int32_t a = -1, b = -1;
        for (int32_t j = 0; j < clip->joint_count; ++j) {
            if (!(jw[j].parts & W_FOOT) || (jw[j].parts & (W_TOE | W_END | W_FINGER))) continue;
            if (a < 0) a = j;
            else if (b < 0 && !rc_skeleton_is_descendant(clip, j, a)) b = j;
        }
        if (a < 0 || b < 0) goto done;
        foot[0] = wp[a][0] >= wp[b][0] ? a : b, foot[1] = foot[0] == a ? b : a;
    }
    if (hand[0] < 0 || hand[1] < 0 || hand[0] == hand[1]) {
        int32_t a = -1, b = -1;
        for (int32_t j = 0; j < clip->joint_count; ++j) {
            if (!(jw[j].parts & W_HAND) || (jw[j].parts & (W_FINGER | W_END | W_TWIST))) continue;
            if (a < 0) a = j;
            else if (b < 0 && !rc_skeleton_is_descendant(clip, j, a) && !rc_skeleton_is_descendant(clip, a, j)) b = j;
        }
        if (a < 0 || b < 0) goto done;
        hand[0] = wp[a][0] >= wp[b][0] ? a : b, hand[1] = hand[0] == a ? b : a;
    }
    int32_t pelvis = common_ancestor(clip, foot[0], foot[1]);
    int32_t chest = common_ancestor(clip, hand[0], hand[1]);
    if (pelvis < 0 || chest < 0) goto done;
    for (int k = 0; k < 2; ++k) {
        /* a leg: foot, the nearest ancestor named as a shin (else the foot's parent), and above it
         * the nearest named as a thigh (else the shin's parent) */
        int32_t f = foot[k];
        int32_t sh = named_ancestor(clip, jw, f, W_SHIN, pelvis);
        if (sh < 0) sh = clip->joints[f].parent;
        if (sh < 0 || sh == pelvis) goto done;
        int32_t th = named_ancestor(clip, jw, sh, W_THIGH, pelvis);
        if (th < 0) th = clip->joints[sh].parent;
        if (th < 0 || th == pelvis) goto done;
        m->joint[k == 0 ? RC_BODY_L_FOOT : RC_BODY_R_FOOT] = f;
        m->joint[k == 0 ? RC_BODY_L_SHIN : RC_BODY_R_SHIN] = sh;
        m->joint[k == 0 ? RC_BODY_L_THIGH : RC_BODY_R_THIGH] = th;
        for (int32_t j = 0; j < clip->joint_count; ++j) /* the toe: a child named so, else the foot's first child */
            if (clip->joints[j].parent == f && ((jw[j].parts & W_TOE) || m->joint[k == 0 ? RC_SLOT_L_TOE : RC_SLOT_R_TOE] < 0))
                m->joint[k == 0 ? RC_SLOT_L_TOE : RC_SLOT_R_TOE] = j;
        /* an arm likewise: hand, forearm, upper arm */
        int32_t h = hand[k];
        int32_t fa = named_ancestor(clip, jw, h, W_FOREARM, chest);
        if (fa < 0) fa = clip->joints[h].parent;
        if (fa < 0 || fa == chest) goto done;
        int32_t ua = named_ancestor(clip, jw, fa, W_UPPERARM, chest);
        if (ua < 0 || (jw[ua].parts & W_CLAVICLE)) ua = clip->joints[fa].parent;
        if (ua < 0 || ua == chest) goto done;
        m->joint[k == 0 ? RC_BODY_L_FOREARM : RC_BODY_R_FOREARM] = fa;
        m->joint[k == 0 ? RC_BODY_L_UPPER_ARM : RC_BODY_R_UPPER_ARM] = ua;
        m->joint[k == 0 ? RC_SLOT_L_HAND : RC_SLOT_R_HAND] = h;
    }
    /* the head: named so, below the chest (else the chest's highest child chain's end) */
    int32_t head = -1;
    for (int32_t j = 0; j < clip->joint_count; ++j)
        if ((jw[j].parts & W_HEAD) && !(jw[j].parts & W_END) && rc_skeleton_is_descendant(clip, j, chest) &&
            (head < 0 || depth_of(clip, j) < depth_of(clip, head)))
            head = j;
    if (head < 0) goto done;
    int32_t neck = named_ancestor(clip, jw, head, W_NECK, chest);
    if (neck < 0 && clip->joints[head].parent != chest) neck = clip->joints[head].parent;
    m->joint[RC_BODY_HEAD] = head;
    m->joint[RC_SLOT_NECK] = neck;
    m->joint[RC_BODY_PELVIS] = pelvis;
    m->joint[RC_BODY_CHEST] = chest;
    /* the abdomen: the joint below the chest on the spine, or the chest itself on a one-joint spine */
    int32_t ab = clip->joints[chest].parent;
    m->joint[RC_BODY_ABDOMEN] = (ab < 0 || ab == pelvis || !rc_skeleton_is_descendant(clip, chest, pelvis)) ? chest : ab;
    ok = 1;
done:
    free(jw);
    free(wp);
    return ok;
}

void rc_skeleton_map_detect(const rc_clip* clip, rc_skeleton_map* map)
{
    int best = -1, best_score = -1;
    rc_skeleton_map maps[N_CONVENTIONS];
    char why[200];
    for (int c = 0; c < N_CONVENTIONS; ++c) {
        int score = 10 * fill(clip, &k_conventions[c], &maps[c]);
        for (int h = 0; h < 4; ++h)
            if (k_conventions[c].hints[h] && rc_skeleton_find_joint(clip, k_conventions[c].hints[h]) >= 0) score++;
        /* a convention that maps the whole ragdoll consistently beats one that names more joints
         * but leaves a body unmapped */
        if (rc_skeleton_map_check(clip, &maps[c], why, (int)sizeof why)) score += 1000;
        if (score > best_score) best_score = score, best = c;
    }
    *map = maps[best];
    if (best_score >= 1000) return;
    /* no convention maps every body: guess from the names' words and the hierarchy */
    rc_skeleton_map g;
    if (guess(clip, &g) && rc_skeleton_map_check(clip, &g, why, (int)sizeof why)) {
        *map = g;
        return;
    }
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
            if (map->joint[o] == j && !(b == RC_BODY_CHEST && o == RC_BODY_ABDOMEN)) {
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
