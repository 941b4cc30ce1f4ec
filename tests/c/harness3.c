/* Generic FMI 3.0 Co-Simulation harness, the FMI 3 twin of harness.c (same options, same
 * output): compiled against the official FMI 3.0 headers (fmi3FunctionTypes.h, as fmpy ships
 * them), it loads the binary of an unpacked .fmu (dlopen on Linux, LoadLibrary on Windows) and
 * runs one scenario, printing the requested outputs at every communication point with %.17g.
 * Built for x86_64-linux (gcc) and x86_64-windows (x86_64-w64-mingw32-gcc, run under wine).
 *
 * usage: harness3 FMU_DIR MODEL_IDENTIFIER INSTANTIATION_TOKEN [options]
 *   -h H          communication step size [s] (required)
 *   -n N          number of steps (required)
 *   -t T0         start time (default 0)
 *   -r VR=X       fmi3SetFloat64 before initialization (parameters, start values)
 *   -i VR=N       fmi3SetInt32 before initialization
 *   -b VR=0|1     fmi3SetBoolean before initialization
 *   -u VR=OFFSET,AMP,FREQ,PHASE
 *                 Float64 input u(t) = OFFSET + AMP*sin(2*pi*FREQ*t + PHASE), set at the start
 *                 of every step (and before initialization); FMI 3 holds it over the step
 *   -o VR         a Float64 to print at every communication point (repeat)
 *
 * Output (stdout): "version=<fmi3GetVersion>", then one line per communication point
 * t0, t0+h, ..., t0+N*h: "t y1 y2 ...". FMU log messages go to stderr. Exit status: 0 ok,
 * 2 usage, 3 loading, 4 an FMI call did not return fmi3OK/fmi3Warning.
 */
#define HARNESS_FMI_HEADER "fmi3FunctionTypes.h"
#define HARNESS_PLATFORM_WINDOWS "x86_64-windows"
#define HARNESS_PLATFORM_LINUX "x86_64-linux"
#define HARNESS_PLATFORM_LINUX_AARCH64 "aarch64-linux"
#define HARNESS_VR fmi3ValueReference
#define HARNESS_REAL fmi3Float64
#define HARNESS_INT fmi3Int32
#define HARNESS_BOOL fmi3Boolean
#define HARNESS_USAGE                                                                                      \
    "usage: harness3 FMU_DIR MODEL_IDENTIFIER TOKEN -h H -n N [-t T0] [-r VR=X] [-i VR=N] [-b VR=0|1] "   \
    "[-u VR=OFFSET,AMP,FREQ,PHASE] [-o VR]..."
#define HARNESS_DERIVATIVES 0
#include "harness_common.h"

/* ---- logging ---------------------------------------------------------------------------- */

static const char *status_name(fmi3Status s) {
    switch (s) {
    case fmi3OK: return "OK";
    case fmi3Warning: return "Warning";
    case fmi3Discard: return "Discard";
    case fmi3Error: return "Error";
    case fmi3Fatal: return "Fatal";
    }
    return "?";
}

/* FMI 3 loggers get the message verbatim (no printf formatting). */
static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env;
    fprintf(stderr, "[%s][%s] %s\n", status_name(status), category ? category : "(null category)",
            message ? message : "(null message)");
}

static void check(fmi3Status s, const char *call) {
    if (s != fmi3OK && s != fmi3Warning) die(4, "%s returned fmi3%s", call, status_name(s));
}

int main(int argc, char **argv) {
    static Scenario s;
    parse_scenario(argc, argv, &s);
    const size_t n_real = s.n_real, n_int = s.n_int, n_bool = s.n_bool, n_out = s.n_out, n_in = s.n_in;
    const double h = s.h, t0 = s.t0;

    /* FMI 3 passes the resources as a native path with a trailing separator. */
    char abs_dir[4096], resources[4200];
    lib_handle lib = load_fmu_binary(s.fmu_dir, s.model_id, abs_dir, sizeof abs_dir);
    snprintf(resources, sizeof resources, "%s/resources/", abs_dir);

#define LOAD(name) fmi3##name##TYPE *name = (fmi3##name##TYPE *)symbol(lib, "fmi3" #name)
    LOAD(GetVersion);
    LOAD(InstantiateCoSimulation);
    LOAD(FreeInstance);
    LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode);
    LOAD(Terminate);
    LOAD(SetFloat64);
    LOAD(SetInt32);
    LOAD(SetBoolean);
    LOAD(GetFloat64);
    LOAD(DoStep);
#undef LOAD

    printf("version=%s\n", GetVersion());

    fmi3Instance c = InstantiateCoSimulation("harness3", s.token, resources, fmi3False, fmi3False, fmi3False,
                                             fmi3False, NULL, 0, NULL, logger, NULL);
    if (!c) die(4, "fmi3InstantiateCoSimulation returned NULL (token %s, resources %s)", s.token, resources);

    if (n_real) check(SetFloat64(c, s.real_vr, n_real, s.real_val, n_real), "fmi3SetFloat64 (parameters)");
    if (n_int) check(SetInt32(c, s.int_vr, n_int, s.int_val, n_int), "fmi3SetInt32 (parameters)");
    if (n_bool) check(SetBoolean(c, s.bool_vr, n_bool, s.bool_val, n_bool), "fmi3SetBoolean (parameters)");

    static fmi3ValueReference in_vr[MAX_VARS];
    static fmi3Float64 in_val[MAX_VARS], out_val[MAX_VARS];
    input_vrs(&s, in_vr);
    input_values(&s, t0, in_val);
    if (n_in) check(SetFloat64(c, in_vr, n_in, in_val, n_in), "fmi3SetFloat64 (inputs at t0)");

    check(EnterInitializationMode(c, fmi3False, 0.0, t0, fmi3False, 0.0), "fmi3EnterInitializationMode");
    check(ExitInitializationMode(c), "fmi3ExitInitializationMode");

    for (long k = 0; k <= s.n_steps; k++) {
        double t = t0 + (double)k * h; /* no accumulated rounding: identical on both platforms */
        if (n_out) check(GetFloat64(c, s.out_vr, n_out, out_val, n_out), "fmi3GetFloat64 (outputs)");
        print_row(t, out_val, n_out);
        if (k == s.n_steps) break;
        if (n_in) {
            input_values(&s, t, in_val);
            check(SetFloat64(c, in_vr, n_in, in_val, n_in), "fmi3SetFloat64 (inputs)");
        }
        fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
        fmi3Float64 last = -1.0;
        check(DoStep(c, t, h, fmi3True, &event, &terminate, &early, &last), "fmi3DoStep");
        if (event || terminate || early) die(4, "fmi3DoStep: eventHandlingNeeded/terminateSimulation/earlyReturn set");
        if (last != t + h) die(4, "fmi3DoStep: lastSuccessfulTime %.17g, expected %.17g", last, t + h);
    }

    check(Terminate(c), "fmi3Terminate");
    FreeInstance(c);
    unload_library(lib);
    fflush(stdout);
    return 0;
}
