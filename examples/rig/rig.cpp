// kingpin_rig: the TractorSemitrailer FMU in a 1 kHz real-time loop, as rig software runs it.
//
// Links the FMU's shared library directly (no dlopen): the FMI 2.0 functions are called by
// their standard names, declared by the official fmi2Functions.h; value references and the GUID
// come from include/kingpin_fmu.h. Each period it feeds the six road heights zeta_1..zeta_6 of
// an RPC III drive file (road_source 1, first-order hold), steps the FMU by one period and reads
// the kingpin force F. Deadlines are absolute (clock_nanosleep TIMER_ABSTIME on CLOCK_MONOTONIC),
// so the loop never drifts. At the end it writes t,F to a CSV and reports missed deadlines,
// the wake-up jitter histogram and what each FMI call cost.
//
// usage: kingpin_rig DRIVE.rsp [-o F.csv] [--duration S] [--rate HZ] [--speed V] [--fast]
// See README.md.
#include <fmi2Functions.h>
#include <kingpin_fmu.h>

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rpc3.hpp"

namespace {

const char *const USAGE =
    "usage: kingpin_rig DRIVE.rsp [-o F.csv] [--duration S] [--rate HZ] [--speed V] [--fast]\n"
    "  DRIVE.rsp       RPC III drive file with channels zeta_1..zeta_6 [m] (kingpin realize -o drive.rsp)\n"
    "  -o F.csv        where to write t,F (default rig_F.csv)\n"
    "  --duration S    seconds to run (default: the drive file's length)\n"
    "  --rate HZ       loop rate (default 1000)\n"
    "  --speed V       the FMU parameter v [m/s] (default: the FMU's start value)\n"
    "  --fast          no sleeping: run as fast as possible (tests, off-line use)\n";

[[noreturn]] void die(int code, const std::string &msg) {
    std::fprintf(stderr, "kingpin_rig: %s\n", msg.c_str());
    std::exit(code);
}

extern "C" void fmu_logger(fmi2ComponentEnvironment, fmi2String instance, fmi2Status status, fmi2String category,
                           fmi2String message, ...) {
    // Called from inside FMI calls: keep it cheap (the FMU logs only on errors here).
    va_list ap;
    va_start(ap, message);
    std::fprintf(stderr, "kingpin_rig: FMU %s [%s, status %d]: ", instance ? instance : "?", category ? category : "",
                 (int)status);
    std::vfprintf(stderr, message ? message : "", ap);
    std::fputc('\n', stderr);
    va_end(ap);
}

void check(fmi2Status s, const char *call) {
    if (s != fmi2OK && s != fmi2Warning) die(4, std::string(call) + " returned status " + std::to_string((int)s));
}

std::int64_t now_ns() {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (std::int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

timespec to_timespec(std::int64_t ns) {
    timespec ts;
    ts.tv_sec = (time_t)(ns / 1000000000);
    ts.tv_nsec = (long)(ns % 1000000000);
    return ts;
}

double number(const char *opt, const char *s) {
    char *end = nullptr;
    double x = std::strtod(s, &end);
    if (!*s || *end || !std::isfinite(x) || x <= 0.0) die(2, std::string(opt) + " '" + s + "': expected a number > 0");
    return x;
}

// Median and quantiles of per-step durations [ns].
double quantile(std::vector<std::int64_t> v, double q) {
    if (v.empty()) return 0.0;
    std::size_t k = std::min(v.size() - 1, (std::size_t)(q * (double)(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + (long)k, v.end());
    return (double)v[k];
}

}  // namespace

int main(int argc, char **argv) {
    std::string drive_path, out_path = "rig_F.csv";
    double duration = -1.0, rate = 1000.0, speed = -1.0;
    bool fast = false;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        auto value = [&](const char *opt) {
            if (i + 1 >= argc) die(2, std::string(opt) + " needs a value\n" + USAGE);
            return argv[++i];
        };
        if (a == "-o" || a == "--output") out_path = value("-o");
        else if (a == "--duration") duration = number("--duration", value("--duration"));
        else if (a == "--rate") rate = number("--rate", value("--rate"));
        else if (a == "--speed") speed = number("--speed", value("--speed"));
        else if (a == "--fast") fast = true;
        else if (a == "-h" || a == "--help") { std::fputs(USAGE, stdout); return 0; }
        else if (!a.empty() && a[0] == '-') die(2, "unknown option " + a + "\n" + USAGE);
        else if (drive_path.empty()) drive_path = a;
        else die(2, "more than one drive file\n" + std::string(USAGE));
    }
    if (drive_path.empty()) die(2, std::string("no drive file\n") + USAGE);

    // ---- the drive file: six road channels --------------------------------------------------
    rpc3::File drive;
    try {
        drive = rpc3::read(drive_path);
    } catch (const std::exception &e) {
        die(2, e.what());
    }
    const std::vector<double> *zeta[6];
    for (int k = 0; k < 6; k++) {
        std::string name = "zeta_" + std::to_string(k + 1);
        const rpc3::Channel *c = drive.find(name);
        if (!c) die(2, drive_path + ": no channel " + name + " (DESC.CHAN_n); a drive file of kingpin realize has zeta_1..zeta_6");
        zeta[k] = &c->values;
    }
    const std::size_t n_drive = drive.points();
    if (n_drive < 2) die(2, drive_path + ": " + std::to_string(n_drive) + " points, need at least 2");
    const double drive_length = (double)(n_drive - 1) * drive.delta_t;  // last sample time
    const double h = 1.0 / rate;
    if (duration < 0.0) duration = drive_length;
    if (duration > drive_length + 1e-9 * drive_length)
        die(2, "--duration " + std::to_string(duration) + " s is longer than the drive file (" + std::to_string(drive_length) +
                   " s from the first to the last point)");
    const std::size_t steps = (std::size_t)std::floor(duration / h + 1e-9);
    if (steps < 1) die(2, "--duration is shorter than one period");
    // Road height at t by linear interpolation between the drive samples (first-order hold).
    auto road = [&](int k, double t, double *slope) {
        double x = t / drive.delta_t;
        double xr = std::round(x);
        if (std::fabs(x - xr) < 1e-9) x = xr;  // on a drive sample: take it exactly
        std::size_t j = std::min((std::size_t)std::floor(x), n_drive - 2);
        double a = (*zeta[k])[j], b = (*zeta[k])[j + 1];
        if (slope) *slope = (b - a) / drive.delta_t;
        return a + (b - a) * (x - (double)j);
    };
    std::printf("rig: drive %s: %s, DELTA_T %.9g s, %zu points (%.6g s), zeta_1..zeta_6\n", drive_path.c_str(),
                drive.data_type.c_str(), drive.delta_t, n_drive, drive_length);

    // ---- the FMU ---------------------------------------------------------------------------
    fmi2CallbackFunctions callbacks = {fmu_logger, std::calloc, std::free, nullptr, nullptr};
    std::printf("rig: FMU %s, FMI %s, types platform %s\n", KINGPIN_MODEL_IDENTIFIER, fmi2GetVersion(),
                fmi2GetTypesPlatform());
    fmi2Component c = fmi2Instantiate("rig", fmi2CoSimulation, KINGPIN_GUID, nullptr, &callbacks, fmi2False, fmi2False);
    if (!c) die(3, "fmi2Instantiate failed (GUID " KINGPIN_GUID " not the library's?)");
    const fmi2ValueReference vr_source = KINGPIN_VR_road_source, vr_v = KINGPIN_VR_v, vr_F = KINGPIN_VR_F;
    const fmi2ValueReference vr_zeta[6] = {KINGPIN_VR_zeta_1, KINGPIN_VR_zeta_2, KINGPIN_VR_zeta_3,
                                           KINGPIN_VR_zeta_4, KINGPIN_VR_zeta_5, KINGPIN_VR_zeta_6};
    const fmi2Integer order[6] = {1, 1, 1, 1, 1, 1};
    const fmi2Integer source = 1;  // six external road inputs
    check(fmi2SetInteger(c, &vr_source, 1, &source), "fmi2SetInteger(road_source)");
    if (speed > 0.0) check(fmi2SetReal(c, &vr_v, 1, &speed), "fmi2SetReal(v)");
    check(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, (double)steps * h), "fmi2SetupExperiment");
    fmi2Real u[6], du[6];
    for (int k = 0; k < 6; k++) u[k] = road(k, 0.0, &du[k]);
    check(fmi2SetReal(c, vr_zeta, 6, u), "fmi2SetReal(zeta)");
    check(fmi2EnterInitializationMode(c), "fmi2EnterInitializationMode");
    check(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode");

    // ---- real-time set-up: everything allocated before the loop ----------------------------
    std::vector<double> F(steps + 1);
    std::vector<std::int64_t> t_set(steps + 1), t_get(steps + 1), t_step(steps), late(steps);
    std::size_t missed = 0;
    if (!fast) {
        sched_param sp{};
        sp.sched_priority = std::min(80, sched_get_priority_max(SCHED_FIFO));
        if (sched_setscheduler(0, SCHED_FIFO, &sp) == 0)
            std::printf("rig: scheduling: SCHED_FIFO priority %d\n", sp.sched_priority);
        else
            std::printf("rig: scheduling: SCHED_FIFO not permitted (%s): running SCHED_OTHER, expect more jitter\n",
                        std::strerror(errno));
        if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
            std::printf("rig: memory: mlockall(MCL_CURRENT | MCL_FUTURE) locked\n");
        else
            std::printf("rig: memory: mlockall not permitted (%s): pages may fault in the loop\n", std::strerror(errno));
    } else {
        std::printf("rig: scheduling: --fast, no sleeping (no deadlines)\n");
    }

    // ---- the loop ----------------------------------------------------------------------------
    const std::int64_t period = (std::int64_t)std::llround(h * 1e9);
    const std::int64_t start = now_ns();
    for (std::size_t j = 0;; j++) {
        const double t = (double)j * h;
        std::int64_t a = now_ns();
        for (int k = 0; k < 6; k++) u[k] = road(k, std::min(t, drive_length), &du[k]);
        check(fmi2SetReal(c, vr_zeta, 6, u), "fmi2SetReal(zeta)");
        check(fmi2SetRealInputDerivatives(c, vr_zeta, 6, order, du), "fmi2SetRealInputDerivatives");
        std::int64_t b = now_ns();
        check(fmi2GetReal(c, &vr_F, 1, &F[j]), "fmi2GetReal(F)");
        std::int64_t d = now_ns();
        t_set[j] = b - a;
        t_get[j] = d - b;
        if (j == steps) break;
        check(fmi2DoStep(c, t, h, fmi2True), "fmi2DoStep");
        std::int64_t e = now_ns();
        t_step[j] = e - d;
        if (!fast) {
            // Absolute deadline of the next period: no drift, whatever this one cost.
            const std::int64_t deadline = start + (std::int64_t)(j + 1) * period;
            if (e > deadline) {
                missed++;  // the work overran: go on at once (the schedule catches up)
                late[j] = e - deadline;
            } else {
                timespec ts = to_timespec(deadline);
                while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
                }
                late[j] = now_ns() - deadline;
            }
        }
    }
    const double wall = (double)(now_ns() - start) * 1e-9;
    check(fmi2Terminate(c), "fmi2Terminate");
    fmi2FreeInstance(c);
    if (!fast) munlockall();

    // ---- output and report -------------------------------------------------------------------
    {
        std::string part = out_path + ".partial";
        std::FILE *f = std::fopen(part.c_str(), "w");
        if (!f) die(5, part + ": cannot create (" + std::strerror(errno) + ")");
        std::fprintf(f, "t,F\n");
        for (std::size_t j = 0; j <= steps; j++) std::fprintf(f, "%.9g,%.17g\n", (double)j * h, F[j]);
        if (std::fclose(f) != 0 || std::rename(part.c_str(), out_path.c_str()) != 0) {
            std::remove(part.c_str());
            die(5, out_path + ": write failed (" + std::strerror(errno) + ")");
        }
    }
    std::printf("rig: steps %zu of h = %.6g s (%.6g Hz), simulated %.6g s, wall %.6g s\n", steps, h, rate,
                (double)steps * h, wall);
    if (!fast) {
        std::printf("rig: missed deadlines %zu of %zu\n", missed, steps);
        // Wake-up lateness: when the loop resumed after its deadline (or how late an overrun ended).
        static const double edges_us[] = {10, 20, 50, 100, 200, 500, 1000};
        const int nb = sizeof edges_us / sizeof edges_us[0];
        std::size_t count[nb + 1] = {};
        for (std::int64_t x : late) {
            int b = 0;
            while (b < nb && (double)x * 1e-3 >= edges_us[b]) b++;
            count[b]++;
        }
        std::printf("rig: wake-up jitter (lateness after the deadline) [us]: median %.1f, p99 %.1f, max %.1f\n",
                    quantile(late, 0.5) * 1e-3, quantile(late, 0.99) * 1e-3,
                    (double)*std::max_element(late.begin(), late.end()) * 1e-3);
        for (int b = 0; b <= nb; b++) {
            char range[32];
            if (b == 0) std::snprintf(range, sizeof range, "< %g", edges_us[0]);
            else if (b == nb) std::snprintf(range, sizeof range, ">= %g", edges_us[nb - 1]);
            else std::snprintf(range, sizeof range, "%g-%g", edges_us[b - 1], edges_us[b]);
            std::printf("rig:   jitter %-10s us: %zu\n", range, count[b]);
        }
    }
    std::printf("rig: fmi2DoStep [us]: median %.2f, p99 %.2f, max %.2f (period %.0f us)\n", quantile(t_step, 0.5) * 1e-3,
                quantile(t_step, 0.99) * 1e-3, (double)*std::max_element(t_step.begin(), t_step.end()) * 1e-3, h * 1e6);
    std::printf("rig: fmi2SetReal + fmi2SetRealInputDerivatives (6 inputs) [us]: median %.2f; fmi2GetReal (F) [us]: median %.2f\n",
                quantile(t_set, 0.5) * 1e-3, quantile(t_get, 0.5) * 1e-3);
    std::printf("rig: wrote %s (%zu rows: t,F)\n", out_path.c_str(), steps + 1);
    return 0;
}
