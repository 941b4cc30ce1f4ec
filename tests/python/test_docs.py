"""Every code block of README.md is either executed here or excluded by name, so an example cannot
rot. The convention (also stated in the README's "How it is checked"):

- The line before each fenced block (blank lines aside) is a marker comment:
  - `<!-- run -->`: the block is executed.
    - A block whose lines start with `$ ` is a transcript: each `$ ` line is a command (a trailing
      `# ...` comment is dropped), the lines up to the next `$ ` line are its expected output.
      `kingpin: ...` and `kingpin <command>: ...` lines are expected on stderr (every stderr line
      of the tool has that prefix, docs/cli.md), all others on stdout, both in order and exactly
      (trailing `# ...` annotation columns dropped); a line ending in `...` matches any line that
      starts with the text before it.
    - Any other block (```sh) is run as a bash script and must exit 0.
  - `<!-- not run: REASON -->`: excluded, with the reason in the README itself (benchmarks, the
    test command itself, the usage synopsis, output of an excluded command).
- Commands run with `target/release` first on PATH (`kingpin` is the release binary built by
  tests/run_all.sh) in a fresh temporary directory in which `.venv` and `target` are links to the
  repository's, so the README's relative paths work and nothing is written into the work tree.
"""
import os
import pathlib
import re
import shlex
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
MARKER = re.compile(r"^<!--\s*(run|not run:(.*?))\s*-->$")
ANNOTATION = re.compile(r"\s+#.*$")
STDERR = re.compile(r"^kingpin( [a-z]+)?: ")


def blocks(text=None):
    """(line number, marker or None, info string, lines) of every fenced block."""
    lines = (README.read_text() if text is None else text).splitlines()
    out, i = [], 0
    while i < len(lines):
        m = re.match(r"^```(\S*)\s*$", lines[i])
        if not m:
            i += 1
            continue
        j = i - 1
        while j >= 0 and not lines[j].strip():
            j -= 1
        marker = lines[j].strip() if j >= 0 and MARKER.match(lines[j].strip()) else None
        end = i + 1
        while end < len(lines) and lines[end].rstrip() != "```":
            end += 1
        assert end < len(lines), f"README.md:{i + 1}: unterminated code block"
        out.append((i + 1, marker, m.group(1), lines[i + 1 : end]))
        i = end + 1
    return out


def runnable():
    return [b for b in blocks() if b[1] == "<!-- run -->"]


def test_every_block_is_marked_run_or_excluded_with_a_reason():
    unmarked = [n for n, marker, _, _ in blocks() if marker is None]
    assert not unmarked, f"README.md code blocks without <!-- run --> or <!-- not run: REASON -->: lines {unmarked}"
    for n, marker, _, _ in blocks():
        m = MARKER.match(marker)
        if m.group(1) != "run":
            assert m.group(2).strip(), f"README.md:{n}: <!-- not run: --> needs a reason"
    assert len(runnable()) >= 5, "the README's examples are no longer marked runnable"


@pytest.fixture(scope="module")
def env():
    release = ROOT / "target" / "release"
    assert (release / "kingpin").exists(), "target/release/kingpin is missing: cargo build --release --bins"
    e = dict(os.environ)
    e["PATH"] = f"{release}{os.pathsep}{e.get('PATH', '')}"
    return e


@pytest.fixture
def workdir(tmp_path):
    for name in [".venv", "target"]:
        (tmp_path / name).symlink_to(ROOT / name)
    return tmp_path


def transcript(lines):
    """[(command, expected lines)] of a `$ ` block."""
    steps = []
    for line in lines:
        if line.startswith("$ "):
            steps.append((ANNOTATION.sub("", line[2:]).strip(), []))
        else:
            assert steps, f"output line before the first command: {line!r}"
            steps[-1][1].append(ANNOTATION.sub("", line).rstrip())
    return steps


def matches(expected, actual):
    if expected.endswith("..."):
        return actual.startswith(expected[:-3])
    return expected == actual


def compare(what, expected, actual):
    assert len(expected) == len(actual) and all(map(matches, expected, actual)), (
        f"{what} differs from the README:\n--- README\n" + "\n".join(expected) + "\n--- program\n" + "\n".join(actual)
    )


def check_transcript(n, lines, env, cwd):
    steps = transcript(lines)
    assert steps
    for cmd, expected in steps:
        r = subprocess.run(shlex.split(cmd), cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, f"README.md:{n}: `{cmd}` exited {r.returncode}: {r.stderr}"
        want_err = [x for x in expected if STDERR.match(x)]
        want_out = [x for x in expected if not STDERR.match(x)]
        compare(f"README.md:{n}: stdout of `{cmd}`", want_out, [x.rstrip() for x in r.stdout.splitlines()])
        compare(f"README.md:{n}: stderr of `{cmd}`", want_err, [x.rstrip() for x in r.stderr.splitlines()])


@pytest.mark.parametrize("block", runnable(), ids=lambda b: f"README.md:{b[0]}")
def test_readme_block_runs_and_prints_what_the_readme_shows(block, env, workdir):
    n, _, info, lines = block
    if any(line.startswith("$ ") for line in lines):
        check_transcript(n, lines, env, workdir)
    else:
        assert info in ("sh", "bash"), f"README.md:{n}: a runnable block is a `$ ` transcript or a sh block"
        r = subprocess.run(
            ["bash", "-euo", "pipefail", "-c", "\n".join(lines)],
            cwd=workdir, env=env, capture_output=True, text=True, timeout=600,
        )
        assert r.returncode == 0, f"README.md:{n}: exited {r.returncode}\n{r.stdout}\n{r.stderr}"


# The harness itself: a README whose table no longer matches the program must fail.
def test_a_changed_number_in_a_shown_table_fails(env, tmp_path):
    n, _, _, lines = next(b for b in runnable() if any(x.startswith("$ kingpin frequencies") for x in b[3]))
    check_transcript(n, lines, env, tmp_path)
    changed = [re.sub(r"^1,1\.27\d+", "1,1.280000", x) for x in lines]
    assert changed != lines
    with pytest.raises(AssertionError, match="differs from the README"):
        check_transcript(n, changed, env, tmp_path)


def test_markers_are_parsed_as_documented():
    text = "a\n\n<!-- run -->\n```sh\ntrue\n```\n<!-- not run: bench -->\n\n```\nx\n```\n```\ny\n```\n"
    got = [(n, m, info, body) for n, m, info, body in blocks(text)]
    assert got == [(4, "<!-- run -->", "sh", ["true"]), (9, "<!-- not run: bench -->", "", ["x"]), (12, None, "", ["y"])]
    assert transcript(["$ kingpin x --csv   # note", "a,b   # c", "kingpin: warning: ..."]) == [
        ("kingpin x --csv", ["a,b", "kingpin: warning: ..."])
    ]
    assert matches("kingpin: warning: road D ...", "kingpin: warning: road D at 25 m/s")
    assert STDERR.match("kingpin analyze: warning: road D") and STDERR.match("kingpin: x")
    assert not STDERR.match("kingpin  frequencies") and not STDERR.match("road,v,sigma_F")
    assert not matches("1,1.28", "1,1.276762")
