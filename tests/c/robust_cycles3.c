/* Whole FMI 3.0 life cycles against the FMU binary, for valgrind memcheck (the FMI 3 twin of
 * robust_cycles.c): instantiate (every 5th with a wrong token: refused) -> parameters ->
 * initialize -> 20 steps with inputs -> FMU state get/serialize/deserialize/set -> refused
 * calls (each an fmi3Error that moves to Terminated, then fmi3Reset) -> free.
 *
 * usage: robust_cycles3 LIBRARY.so TOKEN CYCLES
 * KINGPIN_KEEP_LOADED=1 skips the final dlclose; KINGPIN_LEAK_CONTROL=1 leaks the first instance
 * (the negative control of the leak check).
 * Prints "cycles=N steps=N errors=N expected_errors=N" (errors counted by the logger).
 */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3FunctionTypes.h"

static long errors = 0;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env;
    (void)category;
    (void)message;
    if (status == fmi3Error) errors++;
}

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "missing %s\n", name);
        exit(3);
    }
    return p;
}

#define OK(call)                                                                                   \
    do {                                                                                           \
        fmi3Status s_ = (call);                                                                    \
        if (s_ != fmi3OK && s_ != fmi3Warning) {                                                   \
            fprintf(stderr, "%s failed: %d (line %d)\n", #call, (int)s_, __LINE__);                \
            exit(4);                                                                               \
        }                                                                                          \
    } while (0)

#define REFUSED(call)                                                                              \
    do {                                                                                           \
        if ((call) != fmi3Error) {                                                                 \
            fprintf(stderr, "%s was not refused (line %d)\n", #call, __LINE__);                    \
            exit(4);                                                                               \
        }                                                                                          \
        expected++;                                                                                \
    } while (0)

int main(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: robust_cycles3 LIBRARY TOKEN CYCLES\n");
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 3;
    }
    const char *token = argv[2];
    long cycles = atol(argv[3]), steps = 0, expected = 0;
#define LOAD(name) fmi3##name##TYPE *name = (fmi3##name##TYPE *)sym(lib, "fmi3" #name)
    LOAD(InstantiateCoSimulation);
    LOAD(FreeInstance);
    LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode);
    LOAD(Terminate);
    LOAD(Reset);
    LOAD(SetFloat64);
    LOAD(SetInt32);
    LOAD(GetFloat64);
    LOAD(DoStep);
    LOAD(GetFMUState);
    LOAD(SetFMUState);
    LOAD(FreeFMUState);
    LOAD(SerializedFMUStateSize);
    LOAD(SerializeFMUState);
    LOAD(DeserializeFMUState);
#undef LOAD
    const fmi3ValueReference zeta[6] = {1, 2, 3, 4, 5, 6}, F = 100, road_source = 2000, unknown = 99;
    for (long c = 0; c < cycles; c++) {
        const char *tok = (c % 5 == 4) ? "{not-this-fmu}" : token;
        fmi3Instance inst = InstantiateCoSimulation("cycle", tok, NULL, fmi3False, fmi3False, fmi3False, fmi3False,
                                                    NULL, 0, NULL, logger, NULL);
        if (c % 5 == 4) {
            if (inst) {
                fprintf(stderr, "a wrong token was accepted\n");
                return 4;
            }
            expected++;
            continue;
        }
        if (!inst) return 4;
        fmi3Int32 source = 1 + (fmi3Int32)(c % 3);
        OK(SetInt32(inst, &road_source, 1, &source, 1));
        OK(EnterInitializationMode(inst, fmi3False, 0.0, 0.0, fmi3False, 0.0));
        OK(ExitInitializationMode(inst));
        double t = 0.0, y = 0.0;
        for (int k = 0; k < 20; k++) {
            double u[6];
            for (int i = 0; i < 6; i++) u[i] = 0.01 * sin(7.0 * t + i);
            OK(SetFloat64(inst, zeta, 6, u, 6));
            fmi3Boolean ev, term, early;
            double last;
            OK(DoStep(inst, t, 1e-3, fmi3True, &ev, &term, &early, &last));
            t += 1e-3;
            OK(GetFloat64(inst, &F, 1, &y, 1));
            if (!isfinite(y)) return 4;
            steps++;
        }
        fmi3FMUState st = NULL, st2 = NULL;
        OK(GetFMUState(inst, &st));
        size_t n = 0;
        OK(SerializedFMUStateSize(inst, st, &n));
        fmi3Byte *buf = malloc(n);
        OK(SerializeFMUState(inst, st, buf, n));
        OK(DeserializeFMUState(inst, buf, n, &st2));
        OK(SetFMUState(inst, st2));
        /* Refused calls: each fmi3Error moves the instance to Terminated; fmi3SetFMUState
         * (allowed in every state) brings it back. */
        double nan = NAN, x;
        REFUSED(SetFloat64(inst, zeta, 1, &nan, 1));
        OK(SetFMUState(inst, st));
        REFUSED(GetFloat64(inst, &unknown, 1, &x, 1));
        OK(SetFMUState(inst, st));
        REFUSED(DeserializeFMUState(inst, buf, n / 2, &st2));
        OK(SetFMUState(inst, st));
        REFUSED(SerializeFMUState(inst, st, buf, n - 1));
        OK(Reset(inst));
        REFUSED(DoStep(inst, 0.0, 1e-3, fmi3True, NULL, NULL, NULL, NULL));
        free(buf);
        OK(FreeFMUState(inst, &st2));
        if (c % 2 == 0) OK(FreeFMUState(inst, &st)); /* else: freed with the instance */
        if (c % 3 == 0) {
            OK(Reset(inst));
            OK(EnterInitializationMode(inst, fmi3False, 0.0, 0.0, fmi3False, 0.0));
            OK(ExitInitializationMode(inst));
            OK(Terminate(inst));
        }
        /* Negative control of the leak check: KINGPIN_LEAK_CONTROL=1 leaks the first instance. */
        if (!(c == 0 && getenv("KINGPIN_LEAK_CONTROL"))) FreeInstance(inst);
    }
    if (!getenv("KINGPIN_KEEP_LOADED")) dlclose(lib);
    printf("cycles=%ld steps=%ld errors=%ld expected_errors=%ld\n", cycles, steps, errors, expected);
    return 0;
}
