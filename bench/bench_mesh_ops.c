/* bench_mesh_ops: throughput of the modelling tools (course chapter 3) and how they scale:
 * weld, check, orient, normals with creases and strips on icosahedral spheres of about 0.25,
 * 0.5 and 1 million triangles. Prints millions of triangles per second (median of 5 runs)
 * and, per operation, the 1M rate over the 0.25M rate: close to 1 means linear time (freed
 * memory is kept in the process, see main, so page faults do not dominate). No peer
 * library does these in one piece; meshoptimizer's strips are compared in bench_strips. */
#include <advgl/mesh.h>
#include <advgl/mesh_orient.h>
#include <advgl/mesh_repair.h>
#include <advgl/normals.h>
#include <advgl/strips.h>
#include <advgl/tessellate.h>

#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>

enum { RUNS = 5, SIZES = 3, OPS = 5 };
static const uint32_t frequencies[SIZES] = { 112, 158, 224 }; /* 20 n^2 triangles */
static const char* const op_names[OPS] = { "weld", "check (all)", "orient", "normals (45)",
                                           "strips" };

static void check(adv_result r, const char* what)
{
    if (r != ADV_OK) {
        fprintf(stderr, "bench_mesh_ops: %s: %s\n", what, adv_result_string(r));
        exit(1);
    }
}

/* One run of operation op on m; returns seconds. */
static double run_op(int op, const adv_mesh* m, uint32_t* strip_buffer, size_t strip_capacity)
{
    adv_mesh out = { 0 }, copy = { 0 };
    double t0 = 0;
    switch (op) {
    case 0:
        t0 = adv_time_seconds();
        check(adv_mesh_weld(&out, m, &(adv_mesh_weld_desc){ .positions_only = true }, NULL),
              "weld");
        break;
    case 1: {
        adv_mesh_check_report rep = { 0 };
        t0 = adv_time_seconds();
        check(adv_mesh_check(m, NULL, &rep), "check");
        break;
    }
    case 2:
        check(adv_mesh_copy(&copy, m, NULL), "copy");
        t0 = adv_time_seconds();
        check(adv_mesh_orient(&copy, NULL, NULL), "orient");
        break;
    case 3:
        t0 = adv_time_seconds();
        check(adv_mesh_normals(&out, m, &(adv_normals_desc){ .crease_degrees = 45 }), "normals");
        break;
    default: {
        size_t n = 0;
        t0 = adv_time_seconds();
        check(adv_strips_build(strip_buffer, strip_capacity, m, NULL, &n, NULL), "strips");
        break;
    }
    }
    double t = adv_time_seconds() - t0;
    adv_mesh_deinit(&out);
    adv_mesh_deinit(&copy);
    return t;
}

int main(void)
{
    /* Keep freed memory in the process: otherwise glibc returns each operation's large
     * scratch block to the kernel and the next call pays first-touch page faults, which on
     * this project's virtual machines cost more than the algorithms at 1M triangles (strips
     * ran 0.37x the 0.25M rate that way, 0.76x with this). */
    mallopt(M_MMAP_MAX, 0); /* large blocks from the heap, not fresh mappings */
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    double rate[SIZES][OPS];
    size_t triangles[SIZES];
    for (int s = 0; s < SIZES; s++) {
        adv_mesh m = { 0 };
        check(adv_sphere_subdivided_mesh(
                  &m, &(adv_sphere_subdivided_desc){ .frequency = frequencies[s] }),
              "sphere");
        triangles[s] = m.face_count;
        size_t cap = adv_strips_bound(m.face_count, NULL);
        uint32_t* buffer = malloc(cap * sizeof *buffer);
        if (!buffer)
            check(ADV_ERR_OUT_OF_MEMORY, "strip buffer");
        for (int op = 0; op < OPS; op++) {
            double t[RUNS];
            run_op(op, &m, buffer, cap); /* warm-up: first-touch page faults */
            for (int k = 0; k < RUNS; k++)
                t[k] = run_op(op, &m, buffer, cap);
            rate[s][op] = (double)m.face_count / adv_median(t, RUNS) / 1e6;
        }
        free(buffer);
        adv_mesh_deinit(&m);
    }
    printf("mesh operations on icosahedral spheres: M triangles/s, median of %d runs\n", RUNS);
    printf("%-14s", "operation");
    for (int s = 0; s < SIZES; s++)
        printf(" %9.2fM", (double)triangles[s] / 1e6);
    printf("   1M/0.25M\n");
    for (int op = 0; op < OPS; op++) {
        printf("%-14s", op_names[op]);
        for (int s = 0; s < SIZES; s++)
            printf(" %10.2f", rate[s][op]);
        printf(" %10.2f\n", rate[SIZES - 1][op] / rate[0][op]);
    }
    return 0;
}
