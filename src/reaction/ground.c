#include "reaction/ground.h"

#include <math.h>
#include <string.h>

#include "world/world.h"

int32_t rc_ground_version(const rc_character* c, uint64_t* out_version)
{
    *out_version = c->world->geometry_version;
    return !c->world->any_moving_shape;
}

float rc_ground_y_from(const rc_character* c, float x, float z, float y_from, float normal[3])
{
    /* the controller asks about the same points several times a substep (a foot, a target): the
     * answers of this substep are kept (the world does not move within one; a shape added, removed or moved starts them again) */
    rc_character* m = (rc_character*)c;
    if (m->ground_memo_substep != c->world->substeps || m->ground_memo_version != c->world->geometry_version) {
        m->ground_memo_substep = c->world->substeps, m->ground_memo_version = c->world->geometry_version;
        m->ground_memo_count = 0;
    }
    for (int32_t i = 0; i < m->ground_memo_count; ++i) {
        if (m->ground_memo[i].x == x && m->ground_memo[i].z == z && m->ground_memo[i].from == y_from) {
            if (normal) memcpy(normal, m->ground_memo[i].n, sizeof m->ground_memo[i].n);
            return m->ground_memo[i].y;
        }
    }
    float y, n[3];
    if (!rc_world_ground_at(c->world, x, z, y_from, &y, n)) {
        y = RC_GROUND_NONE;
        n[0] = 0.0f, n[1] = 1.0f, n[2] = 0.0f;
    }
    if (normal) memcpy(normal, n, sizeof n);
    int32_t slot = m->ground_memo_count < 8 ? m->ground_memo_count++ : (int32_t)(c->world->substeps & 7);
    m->ground_memo[slot].x = x, m->ground_memo[slot].z = z, m->ground_memo[slot].from = y_from, m->ground_memo[slot].y = y;
    memcpy(m->ground_memo[slot].n, n, sizeof n);
    return y;
}

float rc_ground_under(const rc_character* c, const float p[3], float normal[3])
{
    float hip[3];
    rc_body_pos(c, RC_BODY_PELVIS, hip);
    return rc_ground_y_from(c, p[0], p[2], hip[1] > p[1] ? hip[1] : p[1], normal);
}

void rc_ground_velocity_under(const rc_character* c, const float p[3], float v[3])
{
    float hip[3];
    rc_body_pos(c, RC_BODY_PELVIS, hip);
    rc_world_ground_velocity(c->world, p[0], p[2], hip[1] > p[1] ? hip[1] : p[1], v);
}

float rc_ground_under_body(const rc_character* c, const rc_transform t[RC_BODY_COUNT], int32_t b, float normal[3])
{
    const float* p = t[b].position;
    float from = t[RC_BODY_PELVIS].position[1] > p[1] ? t[RC_BODY_PELVIS].position[1] : p[1];
    return rc_ground_y_from(c, p[0], p[2], from, normal);
}

float rc_ground_sole_height(const rc_character* c, const rc_transform t[RC_BODY_COUNT], int32_t foot)
{
    return rc_character_sole_y(c, &t[foot], foot) - rc_ground_under_body(c, t, foot, NULL);
}

float rc_ground_gravity(const rc_character* c) { return fabsf(c->world->def.gravity[1]); }

/* Can a foot stand with its centre at (x, z)? Its ground height in *y. */
static int stands(const rc_character* c, int32_t foot, float heading, float ref_y, float x, float z, float* y)
{
    const float hs = c->def.height / 1.75f;
    const float* e = c->desc.bodies[foot].half_extents;
    const float from = ref_y + RC_FOOTHOLD_RISE * hs + 0.5f * hs;
    float n[3];
    float g = rc_ground_y_from(c, x, z, from, n);
    *y = g;
    if (g <= RC_GROUND_NONE || g > ref_y + RC_FOOTHOLD_RISE * hs || g < ref_y - RC_FOOTHOLD_DROP * hs) return 0;
    if (n[1] < cosf(RC_FOOTHOLD_SLOPE)) return 0;
    const float f[2] = {sinf(heading), cosf(heading)}, l[2] = {cosf(heading), -sinf(heading)};
    for (int i = -1; i <= 1; ++i) {
        for (int j = -1; j <= 1; ++j) {
            if (i == 0 && j == 0) continue;
            float px = x + (float)i * e[2] * f[0] + (float)j * e[0] * l[0];
            float pz = z + (float)i * e[2] * f[1] + (float)j * e[0] * l[1];
            float gp = rc_ground_y_from(c, px, pz, from, NULL);
            /* the height the centre's plane has there */
            float plane = g - (n[0] * (px - x) + n[2] * (pz - z)) / n[1];
            if (gp <= RC_GROUND_NONE || fabsf(gp - plane) > RC_FOOTHOLD_FLAT * hs) return 0;
        }
    }
    return 1;
}

int32_t rc_ground_foothold(const rc_character* c, int32_t foot, float heading, float ref_y, const float toward[3], float target[3])
{
    float y;
    if (stands(c, foot, heading, ref_y, target[0], target[2], &y)) {
        target[1] = y;
        return 0;
    }
    const float hs = c->def.height / 1.75f;
    const float ring = 0.03f * hs;
    const int rings = (int)(RC_FOOTHOLD_SEARCH / 0.03f + 0.5f);
    /* directions from the one back toward the stance foot, alternating either side of it */
    float back = atan2f(toward[0] - target[0], toward[2] - target[2]);
    for (int r = 1; r <= rings; ++r) {
        for (int k = 0; k < 16; ++k) {
            int side = (k + 1) / 2 * (k % 2 ? 1 : -1);
            float a = back + (float)side * (2.0f * 3.14159265f / 16.0f);
            float x = target[0] + (float)r * ring * sinf(a), z = target[2] + (float)r * ring * cosf(a);
            if (stands(c, foot, heading, ref_y, x, z, &y)) {
                target[0] = x, target[1] = y, target[2] = z;
                return 1;
            }
        }
    }
    return -1;
}
