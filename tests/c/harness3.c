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
/* C99 printf on mingw (msvcrt's own %g is not guaranteed to round-trip). */
#ifdef _WIN32
#define __USE_MINGW_ANSI_STDIO 1
#else
#define _XOPEN_SOURCE 700 /* realpath */
#endif
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3FunctionTypes.h"

#ifdef _WIN32
#include <windows.h>
#define PLATFORM_DIR "x86_64-windows"
#define LIB_SUFFIX ".dll"
typedef HMODULE lib_handle;
#else
#include <dlfcn.h>
#include <limits.h>
#define PLATFORM_DIR "x86_64-linux"
#define LIB_SUFFIX ".so"
typedef void *lib_handle;
#endif

#define MAX_VARS 512

static const double PI = 3.14159265358979323846;

typedef struct {
    fmi3ValueReference vr;
    double offset, amp, freq, phase;
} SineInput;

static void die(int code, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fputs("harness: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    exit(code);
}

/* ---- loading ---------------------------------------------------------------------------- */

static lib_handle load_library(const char *path) {
#ifdef _WIN32
    HMODULE h = LoadLibraryA(path);
    if (!h) die(3, "LoadLibrary(%s) failed: error %lu", path, (unsigned long)GetLastError());
    return h;
#else
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) die(3, "dlopen(%s) failed: %s", path, dlerror());
    return h;
#endif
}

static void *symbol(lib_handle lib, const char *name) {
#ifdef _WIN32
    void *p = (void *)GetProcAddress(lib, name);
#else
    void *p = dlsym(lib, name);
#endif
    if (!p) die(3, "the binary does not export %s", name);
    return p;
}

static void unload_library(lib_handle lib) {
#ifdef _WIN32
    FreeLibrary(lib);
#else
    dlclose(lib);
#endif
}

/* Absolute path of dir with '/' separators (Windows: "C:/x/y"). */
static void absolute_path(const char *dir, char *out, size_t n) {
#ifdef _WIN32
    DWORD len = GetFullPathNameA(dir, (DWORD)n, out, NULL);
    if (len == 0 || len >= n) die(3, "GetFullPathName(%s) failed", dir);
    for (char *p = out; *p; p++)
        if (*p == '\\') *p = '/';
#else
    char buf[PATH_MAX];
    if (!realpath(dir, buf)) die(3, "FMU directory %s not found", dir);
    if (strlen(buf) + 1 > n) die(3, "path too long: %s", buf);
    strcpy(out, buf);
#endif
}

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

/* ---- argument parsing ------------------------------------------------------------------- */

static double parse_double(const char *s, const char *what) {
    char *end;
    double x = strtod(s, &end);
    if (end == s || *end != '\0') die(2, "%s: '%s' is not a number", what, s);
    return x;
}

static long parse_long(const char *s, const char *what) {
    char *end;
    long x = strtol(s, &end, 10);
    if (end == s || *end != '\0') die(2, "%s: '%s' is not an integer", what, s);
    return x;
}

/* "VR=REST": returns VR, *rest points after '='. */
static fmi3ValueReference parse_vr(const char *arg, const char **rest, const char *opt) {
    const char *eq = strchr(arg, '=');
    if (!eq) die(2, "%s %s: expected VR=VALUE", opt, arg);
    char buf[32];
    size_t len = (size_t)(eq - arg);
    if (len == 0 || len >= sizeof buf) die(2, "%s %s: bad value reference", opt, arg);
    memcpy(buf, arg, len);
    buf[len] = '\0';
    long vr = parse_long(buf, opt);
    if (vr < 0) die(2, "%s %s: negative value reference", opt, arg);
    *rest = eq + 1;
    return (fmi3ValueReference)vr;
}

static void parse_sine(const char *arg, SineInput *u) {
    const char *rest;
    u->vr = parse_vr(arg, &rest, "-u");
    double v[4];
    char buf[256];
    if (strlen(rest) >= sizeof buf) die(2, "-u %s: too long", arg);
    strcpy(buf, rest);
    char *tok = strtok(buf, ",");
    for (int i = 0; i < 4; i++) {
        if (!tok) die(2, "-u %s: expected VR=OFFSET,AMP,FREQ,PHASE", arg);
        v[i] = parse_double(tok, "-u");
        tok = strtok(NULL, ",");
    }
    if (tok) die(2, "-u %s: expected exactly four numbers", arg);
    u->offset = v[0];
    u->amp = v[1];
    u->freq = v[2];
    u->phase = v[3];
}

static double sine_value(const SineInput *u, double t) {
    return u->offset + u->amp * sin(2.0 * PI * u->freq * t + u->phase);
}


int main(int argc, char **argv) {
    if (argc < 4) die(2, "usage: harness3 FMU_DIR MODEL_IDENTIFIER TOKEN -h H -n N [-t T0] [-r VR=X] [-i VR=N] "
                         "[-b VR=0|1] [-u VR=OFFSET,AMP,FREQ,PHASE] [-o VR]...");
    const char *fmu_dir = argv[1], *model_id = argv[2], *token = argv[3];

    static fmi3ValueReference real_vr[MAX_VARS], int_vr[MAX_VARS], bool_vr[MAX_VARS], out_vr[MAX_VARS];
    static fmi3Float64 real_val[MAX_VARS], out_val[MAX_VARS];
    static fmi3Int32 int_val[MAX_VARS];
    static fmi3Boolean bool_val[MAX_VARS];
    static SineInput inputs[MAX_VARS];
    size_t n_real = 0, n_int = 0, n_bool = 0, n_out = 0, n_in = 0;
    double h = 0.0, t0 = 0.0;
    long n_steps = -1;

    for (int a = 4; a < argc; a++) {
        const char *opt = argv[a], *rest;
        if (a + 1 >= argc) die(2, "option %s needs a value", opt);
        const char *arg = argv[++a];
        if (n_real >= MAX_VARS || n_int >= MAX_VARS || n_bool >= MAX_VARS || n_out >= MAX_VARS || n_in >= MAX_VARS)
            die(2, "too many variables (max %d per kind)", MAX_VARS);
        if (strcmp(opt, "-h") == 0) {
            h = parse_double(arg, "-h");
        } else if (strcmp(opt, "-n") == 0) {
            n_steps = parse_long(arg, "-n");
        } else if (strcmp(opt, "-t") == 0) {
            t0 = parse_double(arg, "-t");
        } else if (strcmp(opt, "-r") == 0) {
            real_vr[n_real] = parse_vr(arg, &rest, opt);
            real_val[n_real++] = parse_double(rest, opt);
        } else if (strcmp(opt, "-i") == 0) {
            int_vr[n_int] = parse_vr(arg, &rest, opt);
            int_val[n_int++] = (fmi3Int32)parse_long(rest, opt);
        } else if (strcmp(opt, "-b") == 0) {
            bool_vr[n_bool] = parse_vr(arg, &rest, opt);
            bool_val[n_bool++] = parse_long(rest, opt) != 0;
        } else if (strcmp(opt, "-u") == 0) {
            parse_sine(arg, &inputs[n_in++]);
        } else if (strcmp(opt, "-o") == 0) {
            long vr = parse_long(arg, opt);
            if (vr < 0) die(2, "-o %s: negative value reference", arg);
            out_vr[n_out++] = (fmi3ValueReference)vr;
        } else {
            die(2, "unknown option %s", opt);
        }
    }
    if (!(h > 0.0)) die(2, "-h H must be given and > 0");
    if (n_steps < 0) die(2, "-n N must be given and >= 0");

    /* The binary straight from the unpacked .fmu; FMI 3 passes the resources as a native path
     * with a trailing separator. */
    char abs_dir[4096], lib_path[4600], resources[4200];
    absolute_path(fmu_dir, abs_dir, sizeof abs_dir);
    snprintf(lib_path, sizeof lib_path, "%s/binaries/%s/%s%s", abs_dir, PLATFORM_DIR, model_id, LIB_SUFFIX);
    snprintf(resources, sizeof resources, "%s/resources/", abs_dir);
    lib_handle lib = load_library(lib_path);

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

    fmi3Instance c = InstantiateCoSimulation("harness3", token, resources, fmi3False, fmi3False, fmi3False, fmi3False,
                                             NULL, 0, NULL, logger, NULL);
    if (!c) die(4, "fmi3InstantiateCoSimulation returned NULL (token %s, resources %s)", token, resources);

    if (n_real) check(SetFloat64(c, real_vr, n_real, real_val, n_real), "fmi3SetFloat64 (parameters)");
    if (n_int) check(SetInt32(c, int_vr, n_int, int_val, n_int), "fmi3SetInt32 (parameters)");
    if (n_bool) check(SetBoolean(c, bool_vr, n_bool, bool_val, n_bool), "fmi3SetBoolean (parameters)");

    static fmi3ValueReference in_vr[MAX_VARS];
    static fmi3Float64 in_val[MAX_VARS];
    for (size_t i = 0; i < n_in; i++) in_vr[i] = inputs[i].vr;
    for (size_t i = 0; i < n_in; i++) in_val[i] = sine_value(&inputs[i], t0);
    if (n_in) check(SetFloat64(c, in_vr, n_in, in_val, n_in), "fmi3SetFloat64 (inputs at t0)");

    check(EnterInitializationMode(c, fmi3False, 0.0, t0, fmi3False, 0.0), "fmi3EnterInitializationMode");
    check(ExitInitializationMode(c), "fmi3ExitInitializationMode");

    for (long k = 0; k <= n_steps; k++) {
        double t = t0 + (double)k * h; /* no accumulated rounding: identical on both platforms */
        if (n_out) check(GetFloat64(c, out_vr, n_out, out_val, n_out), "fmi3GetFloat64 (outputs)");
        printf("%.17g", t);
        for (size_t i = 0; i < n_out; i++) printf(" %.17g", out_val[i]);
        putchar('\n');
        if (k == n_steps) break;
        if (n_in) {
            for (size_t i = 0; i < n_in; i++) in_val[i] = sine_value(&inputs[i], t);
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
