#include "reaction/ground.h"

#include <math.h>
#include <string.h>

#include "world/world.h"

float rc_ground_y_from(const rc_character* c, float x, float z, float y_from, float normal[3])
{
    float y, n[3];
    if (!rc_world_ground_at(c->world, x, z, y_from, &y, n)) {
        y = RC_GROUND_NONE;
        n[0] = 0.0f, n[1] = 1.0f, n[2] = 0.0f;
    }
    if (normal) memcpy(normal, n, sizeof n);
    return y;
}

float rc_ground_under(const rc_character* c, const float p[3], float normal[3])
{
    float hip[3];
    rc_body_pos(c, RC_BODY_PELVIS, hip);
    return rc_ground_y_from(c, p[0], p[2], hip[1] > p[1] ? hip[1] : p[1], normal);
}

float rc_ground_sole_height(const rc_character* c, const rc_transform t[RC_BODY_COUNT], int32_t foot)
{
    const float* p = t[foot].position;
    float from = t[RC_BODY_PELVIS].position[1] > p[1] ? t[RC_BODY_PELVIS].position[1] : p[1];
    return rc_character_sole_y(c, &t[foot], foot) - rc_ground_y_from(c, p[0], p[2], from, NULL);
}

float rc_ground_gravity(const rc_character* c) { return fabsf(c->world->def.gravity[1]); }
