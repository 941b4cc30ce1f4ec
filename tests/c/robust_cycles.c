/* Memory check of the whole life cycle, for valgrind memcheck (tests/python/test_robust_valgrind.py,
 * docs/robustness.md):
 *
 *   robust_cycles SO N
 *
 * runs N cycles of instantiate -> initialize (road_source 1, 2, 3 in turn, every 6th cycle mode 2)
 * -> 20 steps (of 1 ms; of 8 s for road_source 3 in every 6th cycle, which crosses a block refill
 * of the streaming road) -> FMU state get/serialize/deserialize/set
 * -> refused calls (unknown value reference, bad step size, NaN input, truncated state, illegal call
 * sequence) -> terminate -> free, with an FMU state left for fmi2FreeInstance every other cycle and
 * a refused fmi2Instantiate (wrong GUID) every fifth. The logger formats every message with
 * vsnprintf, as a printf-style importer would. Prints one summary line; exit status 1 on any
 * unexpected status.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "kingpin_fmu.h"

typedef struct {
    long messages;
    long errors;
} Counts;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    Counts *counts = (Counts *)env;
    char buf[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap); /* the FMU escapes '%', so no argument is read */
    va_end(ap);
    if (!name || !category) {
        fprintf(stderr, "logger got a NULL string\n");
        exit(3);
    }
    counts->messages++;
    if (status >= fmi2Error) counts->errors++;
}

#define LOAD(name)                                                   \
    name##TYPE *name = (name##TYPE *)dlsym(lib, #name);              \
    if (!name) {                                                     \
        fprintf(stderr, "missing symbol %s\n", #name);               \
        return 2;                                                    \
    }
#define EXPECT(call, want)                                                                      \
    do {                                                                                        \
        fmi2Status s_ = (call);                                                                 \
        if (s_ != (want)) {                                                                     \
            fprintf(stderr, "cycle %d: %s returned %d, expected %d\n", cycle, #call, (int)s_, \
                    (int)(want));                                                               \
            return 1;                                                                           \
        }                                                                                       \
    } while (0)

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: robust_cycles SO N\n");
        return 2;
    }
    const int n = atoi(argv[2]);
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    LOAD(fmi2Instantiate) LOAD(fmi2FreeInstance) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2SetReal) LOAD(fmi2SetInteger) LOAD(fmi2GetReal) LOAD(fmi2DoStep)
    LOAD(fmi2Terminate) LOAD(fmi2Reset) LOAD(fmi2SetRealInputDerivatives) LOAD(fmi2GetFMUstate)
    LOAD(fmi2SetFMUstate) LOAD(fmi2FreeFMUstate) LOAD(fmi2SerializedFMUstateSize) LOAD(fmi2SerializeFMUstate)
    LOAD(fmi2DeSerializeFMUstate) LOAD(fmi2SetDebugLogging)

    Counts counts = {0, 0};
    fmi2CallbackFunctions cb;
    memset(&cb, 0, sizeof cb);
    cb.logger = logger;
    cb.componentEnvironment = &counts;
    const fmi2ValueReference in[6] = {KINGPIN_VR_zeta_1, KINGPIN_VR_zeta_2, KINGPIN_VR_zeta_3,
                                      KINGPIN_VR_zeta_4, KINGPIN_VR_zeta_5, KINGPIN_VR_zeta_6};
    const fmi2ValueReference out[4] = {KINGPIN_VR_F, KINGPIN_VR_F_total, KINGPIN_VR_z_T, KINGPIN_VR_sigma_F};
    const fmi2Integer order[6] = {1, 1, 1, 1, 1, 1};
    const fmi2ValueReference vr_source = KINGPIN_VR_road_source, vr_mode = KINGPIN_VR_mode, vr_seed = KINGPIN_VR_seed,
                             vr_v = KINGPIN_VR_v, unknown = 99999;
    long steps = 0, expected_errors = 0;
    double checksum = 0.0;
    int cycle;
    for (cycle = 0; cycle < n; cycle++) {
        char name[64];
        snprintf(name, sizeof name, "cycle %d %%s%%n", cycle);
        if (cycle % 5 == 0) {
            fmi2Component bad = fmi2Instantiate(name, fmi2CoSimulation, "{not-this-fmu}", NULL, &cb, fmi2False, fmi2False);
            if (bad) {
                fprintf(stderr, "a wrong GUID was accepted\n");
                return 1;
            }
            expected_errors++;
        }
        fmi2Component c = fmi2Instantiate(name, fmi2CoSimulation, KINGPIN_GUID, "file:///tmp/with%20space/resources",
                                          &cb, fmi2False, cycle % 7 == 0 ? fmi2True : fmi2False);
        if (!c) {
            fprintf(stderr, "cycle %d: fmi2Instantiate failed\n", cycle);
            return 1;
        }
        /* road_source 1, 2, 3 in turn; every 6th cycle mode 2 (spectral playback of road 3) */
        const fmi2Integer source = 1 + cycle % 3, mode = cycle % 6 == 5 ? 2 : 1, seed = cycle;
        const fmi2Real v = 10.0 + cycle % 20;
        const int n_in = source == 1 ? 6 : source == 2 ? 1 : 0;
        EXPECT(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
        EXPECT(fmi2EnterInitializationMode(c), fmi2OK);
        EXPECT(fmi2SetInteger(c, &vr_source, 1, &source), fmi2OK);
        EXPECT(fmi2SetInteger(c, &vr_mode, 1, &mode), fmi2OK);
        EXPECT(fmi2SetInteger(c, &vr_seed, 1, &seed), fmi2OK);
        EXPECT(fmi2SetReal(c, &vr_v, 1, &v), fmi2OK);
        EXPECT(fmi2ExitInitializationMode(c), fmi2OK);
        /* Every 6th cycle (road_source 3, mode 1) steps 8 s at a time: 8000 internal road
         * substeps per step and, at 136.5 s, a block refill of the streaming road. */
        const double h = source == 3 && mode == 1 && cycle % 2 == 0 ? 8.0 : 1e-3;
        double y[4] = {0, 0, 0, 0};
        fmi2FMUstate s1 = NULL, s2 = NULL;
        for (int i = 0; i < 20; i++) {
            double t = i * h, z[6], dz[6];
            for (int k = 0; k < 6; k++) {
                z[k] = 0.01 * sin(7.0 * t + k);
                dz[k] = 0.07 * cos(7.0 * t + k);
            }
            EXPECT(fmi2SetReal(c, in, n_in, z), fmi2OK);
            EXPECT(fmi2SetRealInputDerivatives(c, in, n_in, order, dz), fmi2OK);
            EXPECT(fmi2DoStep(c, t, h, fmi2True), fmi2OK);
            EXPECT(fmi2GetReal(c, out, 4, y), fmi2OK);
            steps++;
            if (i == 9) EXPECT(fmi2GetFMUstate(c, &s1), fmi2OK);
        }
        checksum += y[0] + y[1] + y[2] + y[3];
        size_t size = 0;
        EXPECT(fmi2SerializedFMUstateSize(c, s1, &size), fmi2OK);
        fmi2Byte *blob = (fmi2Byte *)malloc(size);
        EXPECT(fmi2SerializeFMUstate(c, s1, blob, size), fmi2OK);
        EXPECT(fmi2DeSerializeFMUstate(c, blob, size, &s2), fmi2OK);
        EXPECT(fmi2SetFMUstate(c, s2), fmi2OK);
        EXPECT(fmi2FreeFMUstate(c, &s1), fmi2OK);
        /* refused calls: each logs an error and changes nothing */
        double x = NAN;
        fmi2FMUstate s3 = NULL;
        EXPECT(fmi2GetReal(c, &unknown, 1, y), fmi2Error);
        EXPECT(fmi2DoStep(c, 10 * h, -h, fmi2True), fmi2Error);
        EXPECT(fmi2SetReal(c, in, 1, &x), fmi2Error);
        EXPECT(fmi2DeSerializeFMUstate(c, blob, size / 2, &s3), fmi2Error);
        EXPECT(fmi2EnterInitializationMode(c), fmi2Error);
        expected_errors += 5;
        free(blob);
        EXPECT(fmi2DoStep(c, 10 * h, h, fmi2True), fmi2OK);
        if (cycle % 2) EXPECT(fmi2FreeFMUstate(c, &s2), fmi2OK); /* else fmi2FreeInstance frees it */
        if (cycle % 3 == 0) {
            EXPECT(fmi2Reset(c), fmi2OK);
            EXPECT(fmi2SetDebugLogging(c, fmi2True, 0, NULL), fmi2OK);
            EXPECT(fmi2EnterInitializationMode(c), fmi2OK);
            EXPECT(fmi2ExitInitializationMode(c), fmi2OK);
        }
        EXPECT(fmi2Terminate(c), fmi2OK);
        /* Negative control of the leak check: KINGPIN_LEAK_CONTROL=1 leaks the last instance. */
        if (!(cycle == n - 1 && getenv("KINGPIN_LEAK_CONTROL"))) fmi2FreeInstance(c);
    }
    /* KINGPIN_KEEP_LOADED=1 skips dlclose, so that valgrind can name the frames of what is left. */
    if (!getenv("KINGPIN_KEEP_LOADED")) dlclose(lib);
    printf("cycles=%d steps=%ld messages=%ld errors=%ld expected_errors=%ld checksum=%.6g\n", cycle, steps,
           counts.messages, counts.errors, expected_errors, checksum);
    return counts.errors == expected_errors ? 0 : 1;
}
