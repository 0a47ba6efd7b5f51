/* The C ABI on the walker: load, solve, 1000 real-time ticks, deform and a rendered frame,
 * each compared bit for bit with what the Rust API gives (the files of
 * toonbend_embed::reference), then every error path: a bad rig, NULL pointers, buffers of the
 * wrong size, words and indices out of range. Exits 0 when every check passes.
 *
 * Usage: walker_test WALKER.json REFERENCE_DIR
 * bindings/c/tests/c_program.rs builds it with the system C compiler and runs it (under
 * valgrind with TOONBEND_VALGRIND=1). */

#include "toonbend.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int passed = 0;
static int failed = 0;

#define CHECK(cond, ...)                                                                  \
    do {                                                                                  \
        if (cond) {                                                                       \
            passed++;                                                                     \
        } else {                                                                          \
            failed++;                                                                     \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);                          \
            fprintf(stderr, __VA_ARGS__);                                                 \
            fprintf(stderr, "\n");                                                        \
        }                                                                                 \
    } while (0)

/* A call that must succeed; its message is printed when it does not. */
#define OK(call)                                                                          \
    do {                                                                                  \
        ToonbendStatus status_ = (call);                                                  \
        CHECK(status_ == TOONBEND_OK, "%s returned %d: %s", #call, (int)status_,          \
              toonbend_last_error());                                                     \
    } while (0)

/* A call that must fail with `code`, its message containing `part`. */
#define FAILS(call, code, part)                                                           \
    do {                                                                                  \
        ToonbendStatus status_ = (call);                                                  \
        CHECK(status_ == (code), "%s returned %d, expected %d (%s)", #call, (int)status_, \
              (int)(code), toonbend_last_error());                                        \
        CHECK(strstr(toonbend_last_error(), (part)) != NULL,                              \
              "%s: message \"%s\" lacks \"%s\"", #call, toonbend_last_error(), (part));   \
    } while (0)

static const char *reference_dir;

/* The bytes of a reference file, malloc'd; *len gets their count. */
static unsigned char *read_reference(const char *name, size_t *len) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", reference_dir, name);
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "cannot open %s\n", path);
        exit(2);
    }
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *bytes = malloc(size > 0 ? (size_t)size : 1);
    if (!bytes || fread(bytes, 1, (size_t)size, f) != (size_t)size) {
        fprintf(stderr, "cannot read %s\n", path);
        exit(2);
    }
    fclose(f);
    *len = (size_t)size;
    return bytes;
}

/* Checks that `len` bytes at `got` are the reference file `name`, bit for bit. */
static void same_as_reference(const char *name, const void *got, size_t len) {
    size_t want_len;
    unsigned char *want = read_reference(name, &want_len);
    CHECK(want_len == len, "%s: %zu bytes, the reference has %zu", name, len, want_len);
    if (want_len == len) {
        size_t first = len;
        for (size_t i = 0; i < len; i++) {
            if (((const unsigned char *)got)[i] != want[i]) {
                first = i;
                break;
            }
        }
        CHECK(first == len, "%s differs from the Rust API's from byte %zu", name, first);
    }
    free(want);
}

static const ToonbendVec2 LOCAL_POINTS[4] = {{0.0f, 0.0f}, {10.0f, 2.0f}, {22.5f, 0.0f}, {40.0f, -3.0f}};
enum { POINTS = 4, TICKS = 1000, WIDTH = 160, HEIGHT = 120 };

static void solve_and_compare(const ToonbendRig *rig, size_t walk) {
    ToonbendBends *bends = NULL;
    OK(toonbend_solve(rig, walk, NULL, &bends));
    size_t frames = toonbend_bends_frames(bends), columns = toonbend_bends_bone_count(bends);
    CHECK(frames == toonbend_rig_clip_frames(rig, walk), "frames %zu", frames);
    CHECK(columns > 0 && toonbend_bends_bone(bends, columns) == SIZE_MAX, "columns %zu", columns);
    float *table = malloc(frames * columns * sizeof(float));
    OK(toonbend_bends_copy(bends, table, frames * columns));
    same_as_reference("walk.f32", table, frames * columns * sizeof(float));
    FAILS(toonbend_bends_copy(bends, table, frames * columns - 1), TOONBEND_ERROR_BUFFER,
          "expected");

    /* A frame's arcs carry bone-local points. */
    size_t bones = toonbend_rig_bone_count(rig);
    ToonbendVec2 *world = malloc(bones * POINTS * sizeof(ToonbendVec2));
    for (size_t b = 0; b < bones; b++) {
        OK(toonbend_bends_deform(bends, 7, b, LOCAL_POINTS, world + b * POINTS, POINTS));
    }
    same_as_reference("clip_deform.f32", world, bones * POINTS * sizeof(ToonbendVec2));
    FAILS(toonbend_bends_deform(bends, frames, 0, LOCAL_POINTS, world, POINTS),
          TOONBEND_ERROR_ARGUMENT, "outside the clip");
    FAILS(toonbend_bends_deform(bends, 0, bones, LOCAL_POINTS, world, POINTS),
          TOONBEND_ERROR_ARGUMENT, "bones");
    FAILS(toonbend_bends_deform(bends, 0, 0, NULL, world, POINTS), TOONBEND_ERROR_NULL, "local");
    free(world);
    toonbend_bends_free(bends);

    /* The options, as words. */
    ToonbendOptions options = toonbend_options_default();
    options.smoothing = "spring:0.05";
    options.curve = "sin2";
    options.motion_space = "root";
    options.b_max = 0.5f;
    options.flags = TOONBEND_OPTIONS_CAUSAL;
    OK(toonbend_solve(rig, walk, &options, &bends));
    OK(toonbend_bends_copy(bends, table, frames * columns));
    same_as_reference("walk_options.f32", table, frames * columns * sizeof(float));
    toonbend_bends_free(bends);
    free(table);

    ToonbendOptions bad = toonbend_options_default();
    bad.smoothing = "wobbly";
    bends = NULL;
    FAILS(toonbend_solve(rig, walk, &bad, &bends), TOONBEND_ERROR_ARGUMENT,
          "unknown smoothing \"wobbly\"; possible values: none, paper, gaussian, spring");
    CHECK(bends == NULL, "a failed solve leaves *out alone");
    bad = toonbend_options_default();
    bad.b_max = 7.0f;
    FAILS(toonbend_solve(rig, walk, &bad, &bends), TOONBEND_ERROR_ARGUMENT, "b_max");
    bad = toonbend_options_default();
    bad.flags = 64;
    FAILS(toonbend_solve(rig, walk, &bad, &bends), TOONBEND_ERROR_ARGUMENT, "unknown flags");
    FAILS(toonbend_solve(rig, 99, NULL, &bends), TOONBEND_ERROR_ARGUMENT, "clip 99");
    FAILS(toonbend_solve(NULL, walk, NULL, &bends), TOONBEND_ERROR_NULL, "rig is NULL");
    FAILS(toonbend_solve(rig, walk, NULL, NULL), TOONBEND_ERROR_NULL, "out is NULL");
}

static void ticks_and_compare(const ToonbendRig *rig, size_t walk) {
    size_t bones = toonbend_rig_bone_count(rig), n;
    float *dts = (float *)read_reference("ticks_dt.f32", &n);
    CHECK(n == TICKS * sizeof(float), "ticks_dt.f32 has %zu bytes", n);
    float *frames = (float *)read_reference("ticks_frame.f32", &n);

    ToonbendBender *by_pose = NULL, *by_joints = NULL;
    OK(toonbend_bender_new(rig, NULL, &by_pose));
    ToonbendOptions options = toonbend_options_default();
    options.smoothing = "paper";
    options.v_max = 300.0f;
    OK(toonbend_bender_new(rig, &options, &by_joints));
    CHECK(toonbend_bender_latency(by_pose) == 0 && toonbend_bender_latency(by_joints) == 1,
          "latencies");
    size_t columns = toonbend_bender_bone_count(by_pose);
    CHECK(columns == toonbend_bender_bone_count(by_joints) && columns > 0, "columns %zu", columns);

    ToonbendVec2 world[POINTS];
    FAILS(toonbend_bender_deform(by_pose, 0, LOCAL_POINTS, world, POINTS),
          TOONBEND_ERROR_ARGUMENT, "update the bender");

    ToonbendBonePose *pose = malloc(bones * sizeof(ToonbendBonePose));
    ToonbendVec2 *joints = malloc(2 * bones * sizeof(ToonbendVec2));
    float *rows_pose = malloc(TICKS * columns * sizeof(float));
    float *rows_joints = malloc(TICKS * columns * sizeof(float));
    for (size_t i = 0; i < TICKS; i++) {
        OK(toonbend_rig_sample(rig, walk, frames[i], pose, bones));
        OK(toonbend_bender_update_pose(by_pose, pose, bones, dts[i], rows_pose + i * columns,
                                       columns));
        for (size_t b = 0; b < bones; b++) {
            joints[2 * b] = pose[b].start;
            joints[2 * b + 1] = pose[b].end;
        }
        OK(toonbend_bender_update_joints(by_joints, joints, 2 * bones, dts[i],
                                         rows_joints + i * columns, columns));
    }
    same_as_reference("ticks_pose.f32", rows_pose, TICKS * columns * sizeof(float));
    same_as_reference("ticks_joints.f32", rows_joints, TICKS * columns * sizeof(float));

    ToonbendVec2 *mapped = malloc(bones * POINTS * sizeof(ToonbendVec2));
    for (size_t b = 0; b < bones; b++) {
        OK(toonbend_bender_deform(by_pose, b, LOCAL_POINTS, mapped + b * POINTS, POINTS));
    }
    same_as_reference("ticks_deform.f32", mapped, bones * POINTS * sizeof(ToonbendVec2));

    /* Wrong lengths and NULLs tick nothing and say what was expected. */
    float bends[64];
    FAILS(toonbend_bender_update_pose(by_pose, pose, bones - 1, 0.016f, bends, columns),
          TOONBEND_ERROR_BUFFER, "pose: expected");
    FAILS(toonbend_bender_update_pose(by_pose, pose, bones, 0.016f, bends, columns + 1),
          TOONBEND_ERROR_BUFFER, "bends: expected");
    FAILS(toonbend_bender_update_joints(by_joints, joints, 2 * bones - 1, 0.016f, bends, columns),
          TOONBEND_ERROR_BUFFER, "joints");
    FAILS(toonbend_bender_update_pose(NULL, pose, bones, 0.016f, bends, columns),
          TOONBEND_ERROR_NULL, "bender is NULL");
    FAILS(toonbend_bender_update_pose(by_pose, NULL, bones, 0.016f, bends, columns),
          TOONBEND_ERROR_NULL, "pose is NULL");
    FAILS(toonbend_bender_update_pose(by_pose, pose, bones, 0.016f, NULL, columns),
          TOONBEND_ERROR_NULL, "bends is NULL");
    FAILS(toonbend_bender_update_pose(by_pose, pose, bones, 0.016f,
                                      (float *)((char *)bends + 1), columns),
          TOONBEND_ERROR_ARGUMENT, "aligned");
    FAILS(toonbend_rig_sample(rig, walk, 1.0f, pose, bones + 1), TOONBEND_ERROR_BUFFER, "pose");
    FAILS(toonbend_rig_sample(rig, walk, NAN, pose, bones), TOONBEND_ERROR_ARGUMENT, "finite");
    FAILS(toonbend_bender_deform(by_pose, bones, LOCAL_POINTS, world, POINTS),
          TOONBEND_ERROR_ARGUMENT, "bones");
    /* The bends handed out are still the last good tick's. */
    OK(toonbend_bender_deform(by_pose, 3, LOCAL_POINTS, world, POINTS));
    CHECK(memcmp(world, mapped + 3 * POINTS, sizeof world) == 0, "a refused tick changed nothing");
    /* The outputs may be left out. */
    OK(toonbend_bender_update_pose(by_pose, pose, bones, 0.016f, NULL, 0));
    toonbend_bender_reset(by_pose);
    toonbend_bender_reset(NULL);

    ToonbendBender *refused = NULL;
    options = toonbend_options_default();
    options.smoothing = "gaussian";
    FAILS(toonbend_bender_new(rig, &options, &refused), TOONBEND_ERROR_ARGUMENT,
          "cannot run tick by tick");
    options = toonbend_options_default();
    options.flags = TOONBEND_OPTIONS_STRAIGHT;
    FAILS(toonbend_bender_new(rig, &options, &refused), TOONBEND_ERROR_ARGUMENT, "straight");
    CHECK(refused == NULL, "a refused bender is not handed out");

    free(mapped);
    free(rows_pose);
    free(rows_joints);
    free(joints);
    free(pose);
    free(dts);
    free(frames);
    toonbend_bender_free(by_pose);
    toonbend_bender_free(by_joints);
}

static void render_and_compare(const ToonbendRig *rig, size_t walk) {
    size_t len = WIDTH * HEIGHT * 4;
    unsigned char *rgba = malloc(len);
    OK(toonbend_render(rig, walk, NULL, 5, WIDTH, HEIGHT, rgba, len));
    same_as_reference("frame.rgba", rgba, len);
    FAILS(toonbend_render(rig, walk, NULL, 5, WIDTH, HEIGHT, rgba, len - 4),
          TOONBEND_ERROR_BUFFER, "rgba: expected 76800 bytes");
    FAILS(toonbend_render(rig, walk, NULL, 5, WIDTH, HEIGHT, NULL, len), TOONBEND_ERROR_NULL,
          "rgba");
    FAILS(toonbend_render(rig, walk, NULL, 5, 0, HEIGHT, rgba, 0), TOONBEND_ERROR_ARGUMENT,
          "canvas size");
    size_t throw_clip;
    OK(toonbend_rig_find_clip(rig, "throw", &throw_clip));
    FAILS(toonbend_render(rig, throw_clip, NULL, 100000, WIDTH, HEIGHT, rgba, len),
          TOONBEND_ERROR_ARGUMENT, "outside the clip");
    free(rgba);
}

static void bad_rigs(void) {
    ToonbendRig *rig = NULL;
    FAILS(toonbend_rig_load_path("no/such/rig.json", &rig), TOONBEND_ERROR_IO,
          "no/such/rig.json: no such file");
    FAILS(toonbend_rig_load_path(NULL, &rig), TOONBEND_ERROR_NULL, "path is NULL");
    FAILS(toonbend_rig_load_path("no/such/rig.json", NULL), TOONBEND_ERROR_NULL, "out is NULL");

    const char *not_json = "{ \"format\": \"toonbend/1\", \"fps\": 24,\n  \"bones\": [ oops ] }";
    FAILS(toonbend_rig_load_bytes((const uint8_t *)not_json, strlen(not_json), "broken.json", &rig),
          TOONBEND_ERROR_RIG, "broken.json: line 2, column 14:");
    const char *bad_length =
        "{ \"format\": \"toonbend/1\", \"fps\": 24, \"bones\": [ { \"name\": \"hip\", \"length\": -1 } ] }";
    FAILS(toonbend_rig_load_bytes((const uint8_t *)bad_length, strlen(bad_length), NULL, &rig),
          TOONBEND_ERROR_RIG, "<bytes>: bones[0].length");
    FAILS(toonbend_rig_load_bytes(NULL, 10, NULL, &rig), TOONBEND_ERROR_NULL, "bytes is NULL");
    FAILS(toonbend_rig_load_bytes(NULL, 0, NULL, &rig), TOONBEND_ERROR_RIG, "empty");
    CHECK(rig == NULL, "no rig is handed out for a bad file");

    /* Reading a NULL handle gives nothing, and freeing one is nothing. */
    CHECK(toonbend_rig_bone_count(NULL) == 0 && toonbend_rig_clip_name(NULL, 0) == NULL &&
              toonbend_bends_frames(NULL) == 0 && toonbend_bender_bone(NULL, 0) == SIZE_MAX,
          "NULL handles read as empty");
    toonbend_rig_free(NULL);
    toonbend_bends_free(NULL);
    toonbend_bender_free(NULL);
}

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s WALKER.json REFERENCE_DIR\n", argv[0]);
        return 2;
    }
    reference_dir = argv[2];
    CHECK(toonbend_abi_version() == TOONBEND_ABI_VERSION, "ABI %u, header %u",
          toonbend_abi_version(), TOONBEND_ABI_VERSION);
    CHECK(strcmp(toonbend_last_error(), "") == 0, "no error before any call");

    ToonbendRig *rig = NULL;
    OK(toonbend_rig_load_path(argv[1], &rig));
    if (!rig) {
        return 1;
    }
    size_t walk = 0, thigh = 0;
    OK(toonbend_rig_find_clip(rig, "walk", &walk));
    CHECK(strcmp(toonbend_rig_clip_name(rig, walk), "walk") == 0, "the clip's name");
    OK(toonbend_rig_find_bone(rig, "thigh_r", &thigh));
    CHECK(strcmp(toonbend_rig_bone_name(rig, thigh), "thigh_r") == 0, "the bone's name");
    CHECK(toonbend_rig_bone_name(rig, toonbend_rig_bone_count(rig)) == NULL, "past the last bone");
    FAILS(toonbend_rig_find_bone(rig, "thigh_x", &thigh), TOONBEND_ERROR_ARGUMENT,
          "unknown bone \"thigh_x\" (did you mean \"thigh_r\"?)");
    CHECK(toonbend_rig_fps(rig) == 24.0f, "fps %g", toonbend_rig_fps(rig));

    size_t bones = toonbend_rig_bone_count(rig);
    ToonbendBonePose *pose = malloc(bones * sizeof(ToonbendBonePose));
    OK(toonbend_rig_sample(rig, walk, 3.5f, pose, bones));
    same_as_reference("pose.f32", pose, bones * sizeof(ToonbendBonePose));
    free(pose);

    solve_and_compare(rig, walk);
    /* The bends and benders keep the rig alive: the rig may go first. */
    ToonbendBends *kept = NULL;
    OK(toonbend_solve(rig, walk, NULL, &kept));
    ticks_and_compare(rig, walk);
    render_and_compare(rig, walk);
    toonbend_rig_free(rig);
    CHECK(toonbend_bends_frames(kept) > 0, "bends outlive their rig handle");
    toonbend_bends_free(kept);
    bad_rigs();

    printf("walker_test: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
