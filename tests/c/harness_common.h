/* What harness.c (FMI 2.0) and harness3.c (FMI 3.0) share: the platform, loading the binary of
 * an unpacked .fmu, errors, and the command line of both (same options, same output). Each
 * harness includes it first, after defining
 *   HARNESS_FMI_HEADER      its FMI header ("fmi2FunctionTypes.h" / "fmi3FunctionTypes.h")
 *   HARNESS_PLATFORM_WINDOWS, HARNESS_PLATFORM_LINUX, HARNESS_PLATFORM_LINUX_AARCH64
 *                           its binaries/ folder names (x86-64 Windows, x86-64 Linux, ARM64 Linux)
 *   HARNESS_VR, HARNESS_REAL, HARNESS_INT, HARNESS_BOOL   its value reference, Real, Integer and
 *                           Boolean types
 *   HARNESS_USAGE           the usage line
 *   HARNESS_DERIVATIVES     1 if -d (set input derivatives) is an option, else 0
 */
#ifndef HARNESS_COMMON_H
#define HARNESS_COMMON_H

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

#include HARNESS_FMI_HEADER

#ifdef _WIN32
#include <windows.h>
#define PLATFORM_DIR HARNESS_PLATFORM_WINDOWS
#define LIB_SUFFIX ".dll"
typedef HMODULE lib_handle;
#else
#include <dlfcn.h>
#include <limits.h>
#if defined(__aarch64__)
#define PLATFORM_DIR HARNESS_PLATFORM_LINUX_AARCH64
#elif defined(__x86_64__)
#define PLATFORM_DIR HARNESS_PLATFORM_LINUX
#else
#error "the FMU ships Linux binaries for x86-64 and aarch64 only"
#endif
#define LIB_SUFFIX ".so"
typedef void *lib_handle;
#endif

#define MAX_VARS 512

static const double PI = 3.14159265358979323846;

typedef struct {
    HARNESS_VR vr;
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

/* The binary straight from the unpacked .fmu, as an importer loads it; abs_dir gets the
 * FMU directory's absolute path. */
static lib_handle load_fmu_binary(const char *fmu_dir, const char *model_id, char *abs_dir, size_t n) {
    char lib_path[4600];
    absolute_path(fmu_dir, abs_dir, n);
    snprintf(lib_path, sizeof lib_path, "%s/binaries/%s/%s%s", abs_dir, PLATFORM_DIR, model_id, LIB_SUFFIX);
    return load_library(lib_path);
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
static HARNESS_VR parse_vr(const char *arg, const char **rest, const char *opt) {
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
    return (HARNESS_VR)vr;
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

/* One scenario as the command line gives it. */
typedef struct {
    const char *fmu_dir, *model_id, *token;
    HARNESS_VR real_vr[MAX_VARS], int_vr[MAX_VARS], bool_vr[MAX_VARS], out_vr[MAX_VARS];
    HARNESS_REAL real_val[MAX_VARS];
    HARNESS_INT int_val[MAX_VARS];
    HARNESS_BOOL bool_val[MAX_VARS];
    SineInput inputs[MAX_VARS];
    size_t n_real, n_int, n_bool, n_out, n_in;
    double h, t0;
    long n_steps;
    int set_derivatives;
} Scenario;

static void parse_scenario(int argc, char **argv, Scenario *s) {
    if (argc < 4) die(2, HARNESS_USAGE);
    s->fmu_dir = argv[1];
    s->model_id = argv[2];
    s->token = argv[3];
    s->n_real = s->n_int = s->n_bool = s->n_out = s->n_in = 0;
    s->h = 0.0;
    s->t0 = 0.0;
    s->n_steps = -1;
    s->set_derivatives = 0;

    for (int a = 4; a < argc; a++) {
        const char *opt = argv[a], *rest;
        if (HARNESS_DERIVATIVES && strcmp(opt, "-d") == 0) {
            s->set_derivatives = 1;
            continue;
        }
        if (a + 1 >= argc) die(2, "option %s needs a value", opt);
        const char *arg = argv[++a];
        if (s->n_real >= MAX_VARS || s->n_int >= MAX_VARS || s->n_bool >= MAX_VARS || s->n_out >= MAX_VARS ||
            s->n_in >= MAX_VARS)
            die(2, "too many variables (max %d per kind)", MAX_VARS);
        if (strcmp(opt, "-h") == 0) {
            s->h = parse_double(arg, "-h");
        } else if (strcmp(opt, "-n") == 0) {
            s->n_steps = parse_long(arg, "-n");
        } else if (strcmp(opt, "-t") == 0) {
            s->t0 = parse_double(arg, "-t");
        } else if (strcmp(opt, "-r") == 0) {
            s->real_vr[s->n_real] = parse_vr(arg, &rest, opt);
            s->real_val[s->n_real++] = parse_double(rest, opt);
        } else if (strcmp(opt, "-i") == 0) {
            s->int_vr[s->n_int] = parse_vr(arg, &rest, opt);
            s->int_val[s->n_int++] = (HARNESS_INT)parse_long(rest, opt);
        } else if (strcmp(opt, "-b") == 0) {
            s->bool_vr[s->n_bool] = parse_vr(arg, &rest, opt);
            s->bool_val[s->n_bool++] = parse_long(rest, opt) != 0;
        } else if (strcmp(opt, "-u") == 0) {
            parse_sine(arg, &s->inputs[s->n_in++]);
        } else if (strcmp(opt, "-o") == 0) {
            long vr = parse_long(arg, opt);
            if (vr < 0) die(2, "-o %s: negative value reference", arg);
            s->out_vr[s->n_out++] = (HARNESS_VR)vr;
        } else {
            die(2, "unknown option %s", opt);
        }
    }
    if (!(s->h > 0.0)) die(2, "-h H must be given and > 0");
    if (s->n_steps < 0) die(2, "-n N must be given and >= 0");
}

/* ---- running ---------------------------------------------------------------------------- */

/* The value references of the sine inputs, and their values at t. */
static void input_vrs(const Scenario *s, HARNESS_VR *vr) {
    for (size_t i = 0; i < s->n_in; i++) vr[i] = s->inputs[i].vr;
}

static void input_values(const Scenario *s, double t, HARNESS_REAL *value) {
    for (size_t i = 0; i < s->n_in; i++) value[i] = sine_value(&s->inputs[i], t);
}

/* One line of output: "t y1 y2 ...". */
static void print_row(double t, const HARNESS_REAL *y, size_t n) {
    printf("%.17g", t);
    for (size_t i = 0; i < n; i++) printf(" %.17g", y[i]);
    putchar('\n');
}

#endif
