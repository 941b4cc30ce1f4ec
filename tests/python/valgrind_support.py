"""What the valgrind tests of both FMI editions share (test_robust_valgrind.py,
test_robust_valgrind3.py): the life-cycle harness's summary line and one memcheck run."""
import os
import re
import shutil
import subprocess

VALGRIND = shutil.which("valgrind")


def summary(stdout):
    return {k: float(v) for k, v in (kv.split("=") for kv in stdout.strip().splitlines()[-1].split())}


def memcheck(args, cycles, keep_loaded, leak_control=False):
    """(memory errors, bytes lost by kind, valgrind's log) of the harness command `args` run for
    `cycles` cycles; leaks are not counted as errors. KINGPIN_KEEP_LOADED=1 skips dlclose,
    KINGPIN_LEAK_CONTROL=1 makes the harness leak an instance on purpose."""
    env = dict(os.environ)
    for k in ("KINGPIN_KEEP_LOADED", "KINGPIN_LEAK_CONTROL"):
        env.pop(k, None)
    if keep_loaded:
        env["KINGPIN_KEEP_LOADED"] = "1"
    if leak_control:
        env["KINGPIN_LEAK_CONTROL"] = "1"
    r = subprocess.run(
        [VALGRIND, "--leak-check=full", "--show-leak-kinds=definite,indirect,possible", "--errors-for-leak-kinds=none",
         "--error-exitcode=99", *map(str, args), str(cycles)],
        capture_output=True, text=True, env=env, timeout=900)
    log = r.stderr
    assert r.returncode in (0, 99) and "ERROR SUMMARY:" in log, log[-3000:]
    assert summary(r.stdout)["cycles"] == cycles, r.stdout
    # Either a leak summary or valgrind's "no leaks are possible": a changed format must fail here
    # rather than read as "nothing lost".
    assert "LEAK SUMMARY:" in log or "no leaks are possible" in log, log[-3000:]
    errors = int(re.search(r"ERROR SUMMARY: (\d+) errors", log).group(1))
    lost = {kind: 0 for kind in ("definitely", "indirectly", "possibly")}
    for kind in lost:
        m = re.search(kind + r" lost: ([\d,]+) bytes", log)
        if m:
            lost[kind] = int(m.group(1).replace(",", ""))
    return errors, lost, log
