/* Generic FMI 2.0 Co-Simulation harness: loads the binary of an unpacked .fmu (dlopen on Linux,
 * LoadLibrary on Windows) and runs one scenario given on the command line, printing the
 * requested outputs at every communication point with %.17g. Built from the same source for
 * linux64 (gcc) and win64 (x86_64-w64-mingw32-gcc, run under wine), so that the two binaries of
 * one .fmu can be compared number for number.
 *
 * It knows nothing about the model: value references, GUID and model identifier come from the
 * caller (tests/python/test_win64.py reads them from modelDescription.xml).
 *
 * usage: harness FMU_DIR MODEL_IDENTIFIER GUID [options]
 *   -h H          communication step size [s] (required)
 *   -n N          number of steps (required)
 *   -t T0         start time (default 0)
 *   -r VR=X       fmi2SetReal before initialization (parameters, start values)
 *   -i VR=N       fmi2SetInteger before initialization (Integer and Enumeration variables)
 *   -b VR=0|1     fmi2SetBoolean before initialization
 *   -u VR=OFFSET,AMP,FREQ,PHASE
 *                 real input u(t) = OFFSET + AMP*sin(2*pi*FREQ*t + PHASE) [FREQ in Hz, PHASE in
 *                 rad], set at the start of every step (and before initialization)
 *   -d            also set du/dt by fmi2SetRealInputDerivatives (order 1) before every step
 *   -o VR         a Real to print at every communication point (repeat, printed in this order)
 *
 * Output (stdout): one line "version=<fmi2GetVersion> platform=<fmi2GetTypesPlatform>", then one
 * line per communication point t0, t0+h, ..., t0+N*h: "t y1 y2 ...". FMU log messages go to
 * stderr. Exit status: 0 ok, 2 usage, 3 loading, 4 an FMI call did not return fmi2OK/fmi2Warning.
 */
#define HARNESS_FMI_HEADER "fmi2FunctionTypes.h"
#define HARNESS_PLATFORM_WINDOWS "win64"
#define HARNESS_PLATFORM_LINUX "linux64"
#define HARNESS_PLATFORM_LINUX_AARCH64 "aarch64-linux" /* FMI 3.0 platform tuple; FMI 2.0.4 §2.3 defers to it */
#define HARNESS_VR fmi2ValueReference
#define HARNESS_REAL fmi2Real
#define HARNESS_INT fmi2Integer
#define HARNESS_BOOL fmi2Boolean
#define HARNESS_USAGE                                                                                      \
    "usage: harness FMU_DIR MODEL_IDENTIFIER GUID -h H -n N [-t T0] [-r VR=X] [-i VR=N] [-b VR=0|1] "     \
    "[-u VR=OFFSET,AMP,FREQ,PHASE] [-d] [-o VR]..."
#define HARNESS_DERIVATIVES 1
#include "harness_common.h"

/* file URI of an absolute path, percent-encoding everything outside RFC 3986 unreserved
 * characters, '/' and ':' (the drive colon), as importers do. */
static void file_uri(const char *abs, char *out, size_t n) {
    static const char hex[] = "0123456789ABCDEF";
    size_t k = 0;
    const char *prefix = abs[0] == '/' ? "file://" : "file:///";
    for (const char *p = prefix; *p; p++) out[k++] = *p;
    for (const unsigned char *p = (const unsigned char *)abs; *p; p++) {
        if (k + 4 >= n) die(3, "resource URI too long");
        unsigned char c = *p;
        if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
            c == '.' || c == '_' || c == '~' || c == '/' || c == ':') {
            out[k++] = (char)c;
        } else {
            out[k++] = '%';
            out[k++] = hex[c >> 4];
            out[k++] = hex[c & 15];
        }
    }
    out[k] = '\0';
}

/* ---- logging ---------------------------------------------------------------------------- */

static const char *status_name(fmi2Status s) {
    switch (s) {
    case fmi2OK: return "OK";
    case fmi2Warning: return "Warning";
    case fmi2Discard: return "Discard";
    case fmi2Error: return "Error";
    case fmi2Fatal: return "Fatal";
    case fmi2Pending: return "Pending";
    }
    return "?";
}

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    char text[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(text, sizeof text, message ? message : "(null message)", ap);
    va_end(ap);
    fprintf(stderr, "[%s][%s] %s: %s\n", status_name(status), category ? category : "(null category)",
            instance ? instance : "(null instance)", text);
}

static void check(fmi2Status s, const char *call) {
    if (s != fmi2OK && s != fmi2Warning) die(4, "%s returned fmi2%s", call, status_name(s));
}

static double sine_slope(const SineInput *u, double t) {
    double w = 2.0 * PI * u->freq;
    return u->amp * w * cos(w * t + u->phase);
}

int main(int argc, char **argv) {
    static Scenario s;
    parse_scenario(argc, argv, &s);
    const size_t n_real = s.n_real, n_int = s.n_int, n_bool = s.n_bool, n_out = s.n_out, n_in = s.n_in;
    const double h = s.h, t0 = s.t0;

    char abs_dir[4096], resources[4200], uri[13000];
    lib_handle lib = load_fmu_binary(s.fmu_dir, s.model_id, abs_dir, sizeof abs_dir);
    snprintf(resources, sizeof resources, "%s/resources", abs_dir);
    file_uri(resources, uri, sizeof uri);

#define LOAD(name) fmi2##name##TYPE *name = (fmi2##name##TYPE *)symbol(lib, "fmi2" #name)
    LOAD(GetVersion);
    LOAD(GetTypesPlatform);
    LOAD(Instantiate);
    LOAD(FreeInstance);
    LOAD(SetupExperiment);
    LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode);
    LOAD(Terminate);
    LOAD(SetReal);
    LOAD(SetInteger);
    LOAD(SetBoolean);
    LOAD(GetReal);
    LOAD(SetRealInputDerivatives);
    LOAD(DoStep);
#undef LOAD

    printf("version=%s platform=%s\n", GetVersion(), GetTypesPlatform());

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = Instantiate("harness", fmi2CoSimulation, s.token, uri, &callbacks, fmi2False, fmi2False);
    if (!c) die(4, "fmi2Instantiate returned NULL (GUID %s, resources %s)", s.token, uri);

    check(SetupExperiment(c, fmi2False, 0.0, t0, fmi2False, 0.0), "fmi2SetupExperiment");
    if (n_real) check(SetReal(c, s.real_vr, n_real, s.real_val), "fmi2SetReal (parameters)");
    if (n_int) check(SetInteger(c, s.int_vr, n_int, s.int_val), "fmi2SetInteger (parameters)");
    if (n_bool) check(SetBoolean(c, s.bool_vr, n_bool, s.bool_val), "fmi2SetBoolean (parameters)");

    static fmi2ValueReference in_vr[MAX_VARS];
    static fmi2Real in_val[MAX_VARS], in_der[MAX_VARS], out_val[MAX_VARS];
    static fmi2Integer in_order[MAX_VARS];
    input_vrs(&s, in_vr);
    for (size_t i = 0; i < n_in; i++) in_order[i] = 1;
    /* Inputs at t0 also go in before initialization, so the initial outputs see them. */
    input_values(&s, t0, in_val);
    if (n_in) check(SetReal(c, in_vr, n_in, in_val), "fmi2SetReal (inputs at t0)");

    check(EnterInitializationMode(c), "fmi2EnterInitializationMode");
    check(ExitInitializationMode(c), "fmi2ExitInitializationMode");

    for (long k = 0; k <= s.n_steps; k++) {
        double t = t0 + (double)k * h; /* no accumulated rounding: identical on both platforms */
        if (n_out) check(GetReal(c, s.out_vr, n_out, out_val), "fmi2GetReal (outputs)");
        print_row(t, out_val, n_out);
        if (k == s.n_steps) break;
        if (n_in) {
            input_values(&s, t, in_val);
            check(SetReal(c, in_vr, n_in, in_val), "fmi2SetReal (inputs)");
            if (s.set_derivatives) {
                for (size_t i = 0; i < n_in; i++) in_der[i] = sine_slope(&s.inputs[i], t);
                check(SetRealInputDerivatives(c, in_vr, n_in, in_order, in_der), "fmi2SetRealInputDerivatives");
            }
        }
        check(DoStep(c, t, h, fmi2True), "fmi2DoStep");
    }

    check(Terminate(c), "fmi2Terminate");
    FreeInstance(c);
    unload_library(lib);
    fflush(stdout);
    return 0;
}
