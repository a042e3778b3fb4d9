#include "motion/bvh.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"

/* ---------------------------------------------------------------------------------------------
 * Tokens: whitespace-separated words, with '{' and '}' split off even when glued to a word.
 * ------------------------------------------------------------------------------------------- */

typedef struct lexer {
    const char* p;
    const char* end;
    int32_t line; /* 1-based line of the next character */
} lexer;

typedef struct token {
    const char* s;
    size_t n;
    int32_t line; /* 0 at the end of the input */
} token;

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

static token next_token(lexer* lx)
{
    while (lx->p < lx->end && is_space(*lx->p)) {
        if (*lx->p == '\n') lx->line++;
        lx->p++;
    }
    token t = {lx->p, 0, lx->line};
    if (lx->p >= lx->end) {
        t.line = 0;
        return t;
    }
    if (*lx->p == '{' || *lx->p == '}') {
        lx->p++;
        t.n = 1;
        return t;
    }
    while (lx->p < lx->end && !is_space(*lx->p) && *lx->p != '{' && *lx->p != '}') lx->p++;
    t.n = (size_t)(lx->p - t.s);
    return t;
}

static int tok_is(token t, const char* word)
{
    size_t n = strlen(word);
    return t.n == n && memcmp(t.s, word, n) == 0;
}

/* Quotes a token for an error message (truncated, non-printable bytes shown as '?'). */
static const char* tok_show(token t, char buf[48])
{
    if (t.line == 0) return "end of file";
    size_t n = t.n < 40 ? t.n : 40;
    buf[0] = '\'';
    for (size_t i = 0; i < n; ++i) {
        unsigned char c = (unsigned char)t.s[i];
        buf[1 + i] = (c >= 32 && c < 127) ? (char)c : '?';
    }
    buf[1 + n] = '\'';
    buf[2 + n] = '\0';
    if (t.n > 40) memcpy(buf + 2 + n, "...", 4);
    return buf;
}

/* A finite float from a token; 0 if it is not exactly one number. */
static int tok_float(token t, float* out)
{
    char buf[64];
    if (t.line == 0 || t.n == 0 || t.n >= sizeof buf) return 0;
    memcpy(buf, t.s, t.n);
    buf[t.n] = '\0';
    char* endp = NULL;
    double v = strtod(buf, &endp);
    if (endp != buf + t.n || !isfinite(v) || fabs(v) > 3.0e38) return 0;
    *out = (float)v;
    return 1;
}

/* A non-negative integer from a token; 0 if it is not one or exceeds max. */
static int tok_count(token t, int64_t max, int64_t* out)
{
    if (t.line == 0 || t.n == 0 || t.n > 18) return 0;
    int64_t v = 0;
    for (size_t i = 0; i < t.n; ++i) {
        if (t.s[i] < '0' || t.s[i] > '9') return 0;
        v = v * 10 + (t.s[i] - '0');
    }
    if (v > max) return 0;
    *out = v;
    return 1;
}

static int channel_type(token t)
{
    static const char* names[6] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    for (int i = 0; i < 6; ++i)
        if (tok_is(t, names[i])) return i;
    return -1;
}

#define PARSE_FAIL(line, ...) parse_fail(out, (line), __VA_ARGS__)

static int32_t parse_fail(rc_clip* out, int32_t line, const char* fmt, ...) RC_PRINTF(3, 4);
static int32_t parse_fail(rc_clip* out, int32_t line, const char* fmt, ...)
{
    char msg[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    rc_clip_free(out);
    if (line > 0) return rc_fail(RC_ERR_PARSE, "BVH line %d: %s", (int)line, msg);
    return rc_fail(RC_ERR_PARSE, "BVH: %s", msg);
}

static int32_t oom(rc_clip* out)
{
    rc_clip_free(out);
    return rc_fail(RC_ERR_OUT_OF_MEMORY, "BVH: out of memory");
}

/* Reads "OFFSET x y z" into v (scaled). */
static int32_t parse_offset(lexer* lx, float scale, float v[3], rc_clip* out)
{
    char b[48];
    token t = next_token(lx);
    if (!tok_is(t, "OFFSET")) return PARSE_FAIL(t.line ? t.line : lx->line, "expected OFFSET, found %s", tok_show(t, b));
    for (int i = 0; i < 3; ++i) {
        token n = next_token(lx);
        if (!tok_float(n, &v[i]))
            return PARSE_FAIL(n.line ? n.line : lx->line, "OFFSET needs 3 numbers; found %s", tok_show(n, b));
        v[i] *= scale;
        if (!(fabsf(v[i]) <= RC_BVH_MAX_LENGTH))
            return PARSE_FAIL(n.line, "OFFSET %s is %g m after the load scale, beyond +-%g m", tok_show(n, b), (double)v[i],
                              (double)RC_BVH_MAX_LENGTH);
    }
    return RC_OK;
}

static int32_t parse_hierarchy(lexer* lx, float scale, rc_clip* out)
{
    char b[48];
    int32_t stack[RC_BVH_MAX_DEPTH + 1]; /* joint index per open JOINT/ROOT block */
    int32_t depth = 0, capacity = 0, roots = 0;

    token t = next_token(lx);
    if (!tok_is(t, "HIERARCHY"))
        return PARSE_FAIL(t.line ? t.line : 1, "expected HIERARCHY at the start, found %s", tok_show(t, b));
    for (;;) {
        t = next_token(lx);
        if (t.line == 0) return PARSE_FAIL(lx->line, "the file ends inside HIERARCHY (missing MOTION)");
        if (tok_is(t, "MOTION")) {
            if (depth != 0) return PARSE_FAIL(t.line, "MOTION before the hierarchy's '}' (%d unclosed)", (int)depth);
            break;
        }
        int is_root = tok_is(t, "ROOT"), is_joint = tok_is(t, "JOINT");
        if (is_root || is_joint) {
            if (is_root && depth != 0) return PARSE_FAIL(t.line, "ROOT inside another joint");
            if (is_joint && depth == 0) return PARSE_FAIL(t.line, "JOINT outside the ROOT block");
            if (is_root && ++roots > 1)
                return PARSE_FAIL(t.line, "a second ROOT: multiple skeletons in one file are not supported");
            if (depth >= RC_BVH_MAX_DEPTH) return PARSE_FAIL(t.line, "joints nested deeper than %d", RC_BVH_MAX_DEPTH);
            if (out->joint_count >= RC_BVH_MAX_JOINTS) return PARSE_FAIL(t.line, "more than %d joints", RC_BVH_MAX_JOINTS);
            token name = next_token(lx);
            if (name.line != t.line || name.n == 0 || tok_is(name, "{") || tok_is(name, "}"))
                return PARSE_FAIL(t.line, "%s needs a name on the same line", is_root ? "ROOT" : "JOINT");
            if (name.n >= RC_BVH_NAME_MAX)
                return PARSE_FAIL(t.line, "joint name longer than %d characters", RC_BVH_NAME_MAX - 1);
            /* Names with spaces (rare) are joined with '_'. */
            if (out->joint_count == capacity) {
                int32_t nc = capacity ? capacity * 2 : 32;
                rc_bvh_joint* nj = (rc_bvh_joint*)realloc(out->joints, (size_t)nc * sizeof *nj);
                if (!nj) return oom(out);
                out->joints = nj, capacity = nc;
            }
            rc_bvh_joint* j = &out->joints[out->joint_count];
            memset(j, 0, sizeof *j);
            memcpy(j->name, name.s, name.n);
            j->name[name.n] = '\0';
            for (;;) { /* further words on the name's line belong to the name */
                const char* save = lx->p;
                int32_t save_line = lx->line;
                token more = next_token(lx);
                if (more.line != t.line || tok_is(more, "{") || tok_is(more, "}")) { /* a brace is structure, never part of a name */
                    lx->p = save, lx->line = save_line;
                    break;
                }
                size_t len = strlen(j->name);
                if (len + 1 + more.n >= RC_BVH_NAME_MAX)
                    return PARSE_FAIL(t.line, "joint name longer than %d characters", RC_BVH_NAME_MAX - 1);
                j->name[len] = '_';
                memcpy(j->name + len + 1, more.s, more.n);
                j->name[len + 1 + more.n] = '\0';
            }
            for (int32_t k = 0; k < out->joint_count; ++k)
                if (strcmp(out->joints[k].name, j->name) == 0)
                    return PARSE_FAIL(t.line, "duplicate joint name '%s'", j->name);
            j->parent = depth > 0 ? stack[depth - 1] : -1;
            j->first_channel = out->channel_count;
            token open = next_token(lx);
            if (!tok_is(open, "{")) return PARSE_FAIL(open.line ? open.line : lx->line, "expected '{' after %s %s, found %s",
                                                       is_root ? "ROOT" : "JOINT", j->name, tok_show(open, b));
            int32_t r = parse_offset(lx, scale, j->offset, out);
            if (r != RC_OK) return r;
            j = &out->joints[out->joint_count];
            token ch = next_token(lx);
            if (!tok_is(ch, "CHANNELS"))
                return PARSE_FAIL(ch.line ? ch.line : lx->line, "expected CHANNELS in joint '%s', found %s", j->name, tok_show(ch, b));
            int64_t n = 0;
            token cn = next_token(lx);
            if (!tok_count(cn, 6, &n))
                return PARSE_FAIL(cn.line ? cn.line : lx->line, "CHANNELS count must be 0..6, found %s", tok_show(cn, b));
            int seen = 0;
            for (int64_t k = 0; k < n; ++k) {
                token c = next_token(lx);
                int type = channel_type(c);
                if (type < 0)
                    return PARSE_FAIL(c.line ? c.line : lx->line,
                                      "joint '%s' declares %d channels but channel %d is %s (not Xposition..Zrotation)",
                                      j->name, (int)n, (int)k + 1, tok_show(c, b));
                if (seen & (1 << type)) return PARSE_FAIL(c.line, "joint '%s' repeats channel %s", j->name, tok_show(c, b));
                seen |= 1 << type;
                j->channels[k] = (int8_t)type;
            }
            j->channel_count = (int32_t)n;
            out->channel_count += (int32_t)n;
            stack[depth++] = out->joint_count;
            out->joint_count++;
            continue;
        }
        if (tok_is(t, "End")) {
            token site = next_token(lx);
            if (!tok_is(site, "Site")) return PARSE_FAIL(t.line, "expected 'End Site', found 'End' %s", tok_show(site, b));
            if (depth == 0) return PARSE_FAIL(t.line, "End Site outside a joint");
            token open = next_token(lx);
            if (!tok_is(open, "{")) return PARSE_FAIL(open.line ? open.line : lx->line, "expected '{' after End Site");
            rc_bvh_joint* j = &out->joints[stack[depth - 1]];
            float v[3];
            int32_t r = parse_offset(lx, scale, v, out);
            if (r != RC_OK) return r;
            j = &out->joints[stack[depth - 1]];
            if (!j->has_end_site) { /* a second End Site under one joint is legal but unused */
                j->has_end_site = 1;
                memcpy(j->end_offset, v, sizeof v);
            }
            token close = next_token(lx);
            if (!tok_is(close, "}"))
                return PARSE_FAIL(close.line ? close.line : lx->line, "expected '}' to close End Site, found %s", tok_show(close, b));
            continue;
        }
        if (tok_is(t, "}")) {
            if (depth == 0) return PARSE_FAIL(t.line, "unbalanced '}'");
            depth--;
            continue;
        }
        return PARSE_FAIL(t.line, "expected JOINT, End Site, '}' or MOTION, found %s", tok_show(t, b));
    }
    if (out->joint_count == 0) return PARSE_FAIL(t.line, "the hierarchy has no ROOT");
    if (out->channel_count == 0) return PARSE_FAIL(t.line, "the hierarchy has no channels");
    return RC_OK;
}

/* The frames: one line each, exactly channel_count numbers per line. */
static int32_t parse_motion(lexer* lx, float scale, rc_clip* out)
{
    char b[48];
    token t = next_token(lx);
    int64_t frames = 0;
    if (!tok_is(t, "Frames:")) return PARSE_FAIL(t.line ? t.line : lx->line, "expected 'Frames:', found %s", tok_show(t, b));
    token n = next_token(lx);
    if (!tok_count(n, RC_BVH_MAX_FRAMES, &frames))
        return PARSE_FAIL(n.line ? n.line : lx->line, "'Frames:' needs a count in [0, %d], found %s", RC_BVH_MAX_FRAMES,
                          tok_show(n, b));
    if (frames * (int64_t)out->channel_count > RC_BVH_MAX_VALUES)
        return PARSE_FAIL(n.line, "%lld frames x %d channels is more than %d values", (long long)frames,
                          (int)out->channel_count, RC_BVH_MAX_VALUES);
    token f1 = next_token(lx), f2 = next_token(lx);
    if (!tok_is(f1, "Frame") || !tok_is(f2, "Time:"))
        return PARSE_FAIL(f1.line ? f1.line : lx->line, "expected 'Frame Time:', found %s", tok_show(f1, b));
    token ft = next_token(lx);
    float frame_time = 0.0f;
    if (!tok_float(ft, &frame_time) || !(frame_time >= RC_BVH_MIN_FRAME_TIME) || frame_time > RC_BVH_MAX_FRAME_TIME)
        return PARSE_FAIL(ft.line ? ft.line : lx->line, "'Frame Time:' needs seconds in [%g, %g], found %s",
                          (double)RC_BVH_MIN_FRAME_TIME, (double)RC_BVH_MAX_FRAME_TIME, tok_show(ft, b));
    out->frame_time = frame_time;

    /* Reserve no more than the remaining text could hold (2 bytes a value), so a lying count
     * cannot make us allocate much before the data runs out. */
    int64_t fit = (int64_t)(lx->end - lx->p) / (2 * (int64_t)out->channel_count) + 1;
    int64_t reserve = frames < fit ? frames : fit;
    if (reserve > 0) {
        out->data = (float*)malloc((size_t)reserve * (size_t)out->channel_count * sizeof(float));
        if (!out->data) return oom(out);
        out->frame_capacity = (int32_t)reserve;
    }
    int32_t line = ft.line;
    token v = next_token(lx);
    for (int64_t f = 0; f < frames; ++f) {
        if (v.line == 0)
            return PARSE_FAIL(lx->line, "the file ends after %lld of %lld frames (truncated)", (long long)f, (long long)frames);
        line = v.line;
        if (line == ft.line) return PARSE_FAIL(line, "frame data on the 'Frame Time:' line");
        float* row = rc_clip_push_frame(out);
        if (!row) return oom(out);
        int32_t k = 0;
        while (v.line == line) {
            if (k >= out->channel_count)
                return PARSE_FAIL(line, "frame %lld has more than %d values (the hierarchy's channel count)",
                                  (long long)f + 1, (int)out->channel_count);
            if (!tok_float(v, &row[k]))
                return PARSE_FAIL(line, "frame %lld value %d is not a finite number: %s", (long long)f + 1, (int)k + 1,
                                  tok_show(v, b));
            k++;
            v = next_token(lx);
        }
        if (k != out->channel_count)
            return PARSE_FAIL(line, "frame %lld has %d values, expected %d", (long long)f + 1, (int)k,
                              (int)out->channel_count);
        for (int32_t i = 0; i < out->joint_count; ++i) {
            const rc_bvh_joint* j = &out->joints[i];
            for (int32_t c = 0; c < j->channel_count; ++c) {
                float* x = &row[j->first_channel + c];
                int length = j->channels[c] <= RC_CH_ZPOS;
                if (length) *x *= scale;
                float lim = length ? RC_BVH_MAX_LENGTH : RC_BVH_MAX_ANGLE;
                if (!(fabsf(*x) <= lim))
                    return PARSE_FAIL(line, "frame %lld, joint '%s': a %s of %g %s is beyond +-%g", (long long)f + 1, j->name,
                                      length ? "position" : "rotation", (double)*x, length ? "m (after the load scale)" : "deg",
                                      (double)lim);
            }
        }
    }
    if (v.line != 0)
        return PARSE_FAIL(v.line, "more frame data than 'Frames: %lld' declares: %s", (long long)frames, tok_show(v, b));
    return RC_OK;
}

/* BVH is text: a NUL or another control byte is a binary file (or a corrupt one), and a joint
 * name holding one would not survive being saved. Tab, CR, LF, FF and VT are whitespace. */
static int32_t check_text(const char* text, size_t length, rc_clip* out)
{
    int32_t line = 1;
    for (size_t i = 0; i < length; ++i) {
        unsigned char c = (unsigned char)text[i];
        if (c == '\n') line++;
        else if ((c < 32 && !is_space((char)c)) || c == 127)
            return PARSE_FAIL(line, "control byte 0x%02x in the text (not a BVH text file?)", (unsigned)c);
    }
    return RC_OK;
}

int32_t rc_bvh_parse(const char* text, size_t length, float scale, rc_clip* out)
{
    memset(out, 0, sizeof *out);
    int32_t bad = check_text(text, length, out);
    if (bad != RC_OK) return bad;
    lexer lx = {text, text + length, 1};
    /* Skip a UTF-8 byte order mark. */
    if (length >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB && (unsigned char)text[2] == 0xBF)
        lx.p += 3;
    int32_t r = parse_hierarchy(&lx, scale, out);
    if (r != RC_OK) return r;
    r = parse_motion(&lx, scale, out);
    if (r != RC_OK) return r;
    return RC_OK;
}

/* ---------------------------------------------------------------------------------------------
 * Writer
 * ------------------------------------------------------------------------------------------- */

typedef struct sink {
    char* buf;
    int64_t cap, len;
    int failed;
} sink;

static void put(sink* s, const char* fmt, ...) RC_PRINTF(2, 3);
static void put(sink* s, const char* fmt, ...)
{
    char tmp[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n < 0 || n >= (int)sizeof tmp) {
        s->failed = 1;
        return;
    }
    if (s->buf && s->len + n < s->cap) memcpy(s->buf + s->len, tmp, (size_t)n);
    s->len += n;
}

static void indent(sink* s, int depth)
{
    for (int i = 0; i < depth; ++i) put(s, "\t");
}

/* %.9g round-trips a float; trailing noise is avoided by printing the float, not a double
 * computed from it. */
static void put_num(sink* s, float v)
{
    if (v == 0.0f) v = 0.0f; /* no "-0" */
    put(s, "%.9g", (double)v);
}

/* Ends a joint's block (its End Site first, if it has one); depth is the block's own level. */
static void close_joint(sink* s, const rc_bvh_joint* c, int depth, float inv)
{
    if (c->has_end_site) {
        indent(s, depth + 1);
        put(s, "End Site\n");
        indent(s, depth + 1);
        put(s, "{\n");
        indent(s, depth + 2);
        put(s, "OFFSET ");
        for (int k = 0; k < 3; ++k) {
            put_num(s, c->end_offset[k] * inv);
            put(s, k < 2 ? " " : "\n");
        }
        indent(s, depth + 1);
        put(s, "}\n");
    }
    indent(s, depth);
    put(s, "}\n");
}

int64_t rc_bvh_write(const rc_clip* clip, float scale, char* buffer, int64_t capacity)
{
    static const char* names[6] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    sink s = {buffer, capacity, 0, 0};
    const float inv = 1.0f / scale;
    put(&s, "HIERARCHY\n");
    int32_t depth = 0;
    int32_t path[RC_BVH_MAX_DEPTH + 1];
    for (int32_t i = 0; i < clip->joint_count; ++i) {
        const rc_bvh_joint* j = &clip->joints[i];
        /* Close blocks until the open one is this joint's parent. */
        while (depth > 0 && path[depth - 1] != j->parent) {
            depth--;
            close_joint(&s, &clip->joints[path[depth]], depth, inv);
        }
        indent(&s, depth);
        put(&s, "%s %s\n", j->parent < 0 ? "ROOT" : "JOINT", j->name);
        indent(&s, depth);
        put(&s, "{\n");
        indent(&s, depth + 1);
        put(&s, "OFFSET ");
        for (int k = 0; k < 3; ++k) {
            put_num(&s, j->offset[k] * inv);
            put(&s, k < 2 ? " " : "\n");
        }
        indent(&s, depth + 1);
        put(&s, "CHANNELS %d", (int)j->channel_count);
        for (int k = 0; k < j->channel_count; ++k) put(&s, " %s", names[j->channels[k]]);
        put(&s, "\n");
        if (depth >= RC_BVH_MAX_DEPTH) return -1;
        path[depth++] = i;
    }
    while (depth > 0) {
        depth--;
        close_joint(&s, &clip->joints[path[depth]], depth, inv);
    }
    put(&s, "MOTION\nFrames: %d\nFrame Time: %.9g\n", (int)clip->frame_count, (double)clip->frame_time);
    /* Which values are lengths. */
    for (int32_t f = 0; f < clip->frame_count; ++f) {
        const float* row = clip->data + (size_t)f * (size_t)clip->channel_count;
        for (int32_t i = 0; i < clip->joint_count; ++i) {
            const rc_bvh_joint* j = &clip->joints[i];
            for (int k = 0; k < j->channel_count; ++k) {
                float v = row[j->first_channel + k];
                if (j->channels[k] <= RC_CH_ZPOS) v *= inv;
                put_num(&s, v);
                put(&s, (j->first_channel + k + 1 < clip->channel_count) ? " " : "\n");
            }
        }
    }
    if (s.failed) return -1;
    if (s.buf && s.cap > 0) s.buf[s.len < s.cap ? s.len : s.cap - 1] = '\0';
    return s.len;
}

/* ---------------------------------------------------------------------------------------------
 * Clip storage
 * ------------------------------------------------------------------------------------------- */

void rc_clip_free(rc_clip* clip)
{
    free(clip->joints);
    free(clip->data);
    free(clip->contacts);
    memset(clip, 0, sizeof *clip);
}

int32_t rc_clip_copy_skeleton(const rc_clip* src, rc_clip* out)
{
    memset(out, 0, sizeof *out);
    out->joints = (rc_bvh_joint*)malloc((size_t)src->joint_count * sizeof *out->joints);
    if (!out->joints) return RC_ERR_OUT_OF_MEMORY;
    memcpy(out->joints, src->joints, (size_t)src->joint_count * sizeof *out->joints);
    out->joint_count = src->joint_count;
    out->channel_count = src->channel_count;
    out->frame_time = src->frame_time;
    return RC_OK;
}

float* rc_clip_push_frame(rc_clip* clip)
{
    if (clip->frame_count >= RC_BVH_MAX_FRAMES ||
        (int64_t)(clip->frame_count + 1) * clip->channel_count > RC_BVH_MAX_VALUES)
        return NULL;
    if (clip->frame_count == clip->frame_capacity) {
        int64_t nc = clip->frame_capacity ? (int64_t)clip->frame_capacity * 2 : 64;
        if (nc > RC_BVH_MAX_FRAMES) nc = RC_BVH_MAX_FRAMES;
        float* nd = (float*)realloc(clip->data, (size_t)nc * (size_t)clip->channel_count * sizeof(float));
        if (!nd) return NULL;
        clip->data = nd;
        if (clip->contacts) {
            int8_t* ncs = (int8_t*)realloc(clip->contacts, (size_t)nc * 2);
            if (!ncs) return NULL;
            clip->contacts = ncs;
        }
        clip->frame_capacity = (int32_t)nc;
    }
    float* row = clip->data + (size_t)clip->frame_count * (size_t)clip->channel_count;
    if (clip->contacts) clip->contacts[2 * clip->frame_count] = clip->contacts[2 * clip->frame_count + 1] = RC_CONTACT_UNKNOWN;
    clip->frame_count++;
    return row;
}

void rc_clip_erase_frames(rc_clip* clip, int32_t first, int32_t count)
{
    if (first < 0 || count <= 0 || first >= clip->frame_count) return;
    if (count > clip->frame_count - first) count = clip->frame_count - first;
    size_t c = (size_t)clip->channel_count;
    memmove(clip->data + (size_t)first * c, clip->data + (size_t)(first + count) * c,
            (size_t)(clip->frame_count - first - count) * c * sizeof(float));
    if (clip->contacts)
        memmove(clip->contacts + 2 * first, clip->contacts + 2 * (first + count), (size_t)(clip->frame_count - first - count) * 2);
    clip->frame_count -= count;
}
