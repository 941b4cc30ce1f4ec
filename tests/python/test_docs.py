"""Every code block of the user's documents (DOCUMENTS: the README and the guide, the command
line, benchmark and testing pages under docs/) is either executed here or excluded by name, so an
example cannot rot. The convention (also stated in docs/testing.md):

- The line before each fenced block (blank lines aside) is a marker comment:
  - `<!-- run -->`: the block is executed.
    - A block whose lines start with `$ ` is a transcript: each `$ ` line is a command (a trailing
      `# ...` comment is dropped), the lines up to the next `$ ` line are its expected output.
      `kingpin: ...` and `kingpin <command>: ...` lines are expected on stderr (every stderr line
      of the tool has that prefix, docs/cli.md), all others on stdout, both in order and exactly
      (trailing `# ...` annotation columns dropped); a line ending in `...` matches any line that
      starts with the text before it. Every command must exit 0.
    - Any other block (```sh) is run as a bash script and must exit 0.
  - `<!-- not run: REASON -->`: excluded, with the reason in the document itself (benchmarks,
    the test command itself, the usage synopsis, output of an excluded command).
- Commands run with `target/release` first on PATH (`kingpin` is the release binary built by
  tests/run_all.sh) in a fresh temporary directory in which `.venv` and `target` are links to the
  repository's, so the documents' relative paths work and nothing is written into the work tree.

It also checks that every relative link of README.md and docs/*.md names a file that exists and,
after `#`, a heading of that file (GitHub's anchors), so a renamed heading cannot leave a link
dangling.
And it keeps tracker numbers ("issue 12") and commit hashes out of them: a reader of the
repository has neither the tracker nor the history in mind.
"""
import os
import pathlib
import re
import shlex
import subprocess
import unicodedata

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
# The documents whose code blocks are run, and the fewest runnable blocks each must keep (a
# document whose markers were lost would otherwise pass with nothing run).
DOCUMENTS = {
    "README.md": 10,
    "docs/guide.md": 10,
    "docs/cli.md": 3,
    "docs/benchmarks.md": 0,
    "docs/testing.md": 0,
    "docs/sweep.md": 2,
}
MARKER = re.compile(r"^<!--\s*(run|not run:(.*?))\s*-->$")
ANNOTATION = re.compile(r"\s+#.*$")
STDERR = re.compile(r"^kingpin( [a-z]+)?: ")


def blocks(doc="README.md", text=None):
    """(line number, marker or None, info string, lines) of every fenced block of `doc`."""
    lines = ((ROOT / doc).read_text() if text is None else text).splitlines()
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
        assert end < len(lines), f"{doc}:{i + 1}: unterminated code block"
        out.append((i + 1, marker, m.group(1), lines[i + 1 : end]))
        i = end + 1
    return out


def runnable(doc):
    return [b for b in blocks(doc) if b[1] == "<!-- run -->"]


RUNNABLE = [(doc, b) for doc in DOCUMENTS for b in runnable(doc)]


@pytest.mark.parametrize("doc", DOCUMENTS)
def test_every_block_is_marked_run_or_excluded_with_a_reason(doc):
    unmarked = [n for n, marker, _, _ in blocks(doc) if marker is None]
    assert not unmarked, f"{doc}: code blocks without <!-- run --> or <!-- not run: REASON -->: lines {unmarked}"
    for n, marker, _, _ in blocks(doc):
        m = MARKER.match(marker)
        if m.group(1) != "run":
            assert m.group(2).strip(), f"{doc}:{n}: <!-- not run: --> needs a reason"
    assert len(runnable(doc)) >= DOCUMENTS[doc], f"{doc}: fewer than {DOCUMENTS[doc]} examples are marked runnable"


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
        f"{what} differs from the document:\n--- document\n" + "\n".join(expected) + "\n--- program\n" + "\n".join(actual)
    )


def check_transcript(where, lines, env, cwd):
    steps = transcript(lines)
    assert steps
    for cmd, expected in steps:
        r = subprocess.run(shlex.split(cmd), cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, f"{where}: `{cmd}` exited {r.returncode}: {r.stderr}"
        want_err = [x for x in expected if STDERR.match(x)]
        want_out = [x for x in expected if not STDERR.match(x)]
        compare(f"{where}: stdout of `{cmd}`", want_out, [x.rstrip() for x in r.stdout.splitlines()])
        compare(f"{where}: stderr of `{cmd}`", want_err, [x.rstrip() for x in r.stderr.splitlines()])


@pytest.mark.parametrize("doc, block", RUNNABLE, ids=[f"{doc}:{b[0]}" for doc, b in RUNNABLE])
def test_block_runs_and_prints_what_the_document_shows(doc, block, env, workdir):
    n, _, info, lines = block
    where = f"{doc}:{n}"
    if any(line.startswith("$ ") for line in lines):
        check_transcript(where, lines, env, workdir)
    else:
        assert info in ("sh", "bash"), f"{where}: a runnable block is a `$ ` transcript or a sh block"
        r = subprocess.run(
            ["bash", "-euo", "pipefail", "-c", "\n".join(lines)],
            cwd=workdir, env=env, capture_output=True, text=True, timeout=600,
        )
        assert r.returncode == 0, f"{where}: exited {r.returncode}\n{r.stdout}\n{r.stderr}"


# The harness itself: a document whose table no longer matches the program must fail.
def test_a_changed_number_in_a_shown_table_fails(env, tmp_path):
    n, _, _, lines = next(b for b in runnable("README.md") if any(x.startswith("$ kingpin frequencies") for x in b[3]))
    check_transcript(f"README.md:{n}", lines, env, tmp_path)
    changed = [re.sub(r"^1,1\.27\d+", "1,1.280000", x) for x in lines]
    assert changed != lines
    with pytest.raises(AssertionError, match=r"README\.md:\d+: stdout .* differs from the document"):
        check_transcript(f"README.md:{n}", changed, env, tmp_path)


def test_markers_are_parsed_as_documented():
    text = "a\n\n<!-- run -->\n```sh\ntrue\n```\n<!-- not run: bench -->\n\n```\nx\n```\n```\ny\n```\n"
    got = [(n, m, info, body) for n, m, info, body in blocks(text=text)]
    assert got == [(4, "<!-- run -->", "sh", ["true"]), (9, "<!-- not run: bench -->", "", ["x"]), (12, None, "", ["y"])]
    assert transcript(["$ kingpin x --csv   # note", "a,b   # c", "kingpin: warning: ..."]) == [
        ("kingpin x --csv", ["a,b", "kingpin: warning: ..."])
    ]
    assert matches("kingpin: warning: road D ...", "kingpin: warning: road D at 25 m/s")
    assert STDERR.match("kingpin analyze: warning: road D") and STDERR.match("kingpin: x")
    assert not STDERR.match("kingpin  frequencies") and not STDERR.match("road,v,sigma_F")
    assert not matches("1,1.28", "1,1.276762")


# Links: every relative link of README.md and docs/*.md resolves, anchors included.
LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)|!\[[^\]]*\]\(([^)\s]+)\)")


def anchor(heading):
    """GitHub's anchor of a heading: lower case, inline code marks and punctuation dropped (letters,
    digits, `_` and `-` kept), each space a `-`."""
    text = heading.strip().lower()
    return "".join(
        "-" if c == " " else c
        for c in text
        if c in " -_" or unicodedata.category(c)[0] in "LN"
    )


def anchors(path):
    """The anchors of a Markdown file's headings (outside code blocks); repeats get -1, -2, ..."""
    seen, out, fenced = {}, set(), False
    for line in path.read_text().splitlines():
        if line.startswith("```"):
            fenced = not fenced
        m = None if fenced else re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if m:
            a = anchor(m.group(1))
            k = seen.get(a, 0)
            seen[a] = k + 1
            out.add(a if k == 0 else f"{a}-{k}")
    return out


def links(path):
    """(line number, target) of every relative link of `path`, outside code blocks."""
    out, fenced = [], False
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if line.startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            continue
        for m in LINK.finditer(re.sub(r"`[^`]*`", "", line)):
            target = m.group(1) or m.group(2)
            if not re.match(r"^[a-z]+:", target):
                out.append((n, target))
    return out


LINKED = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


@pytest.mark.parametrize("path", LINKED, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_relative_link_names_a_file_and_a_heading_that_exist(path):
    bad = []
    for n, target in links(path):
        file, _, frag = target.partition("#")
        dest = (path.parent / file).resolve() if file else path
        if not dest.exists():
            bad.append(f"{path.relative_to(ROOT)}:{n}: {target}: no such file")
        elif frag and dest.suffix == ".md" and frag not in anchors(dest):
            bad.append(f"{path.relative_to(ROOT)}:{n}: {target}: no heading with that anchor")
    assert not bad, "\n".join(bad)


def test_anchors_are_githubs():
    assert anchor("FMI 3.0 Co-Simulation (`TractorSemitrailer_fmi3.fmu`)") == "fmi-30-co-simulation-tractorsemitrailer_fmi3fmu"
    assert anchor("The streaming road that never repeats") == "the-streaming-road-that-never-repeats"
    assert anchor("Beyond 3σ: how often, and how far") == "beyond-3σ-how-often-and-how-far"
    assert anchor("`kingpin road --profile FILE`") == "kingpin-road---profile-file"


# Words a reader can use: the documents name features by what they are, not by a tracker's
# numbers ("issue 12") or by commits, which a reader of the repository has neither of.
TRACKER = re.compile(r"\bissues?\s+#?\d+", re.IGNORECASE)
# A commit hash: 7-40 hex digits with a letter and a digit among them, not part of a number
# (1.951219512e-2) or of a longer word.
HASH = re.compile(r"(?<![\w.+-])(?=[0-9a-f]*[a-f])(?=[0-9a-f]*\d)[0-9a-f]{7,40}(?![\w+-])")


def tracker_words(text):
    return [m.group(0) for m in TRACKER.finditer(text)] + [m.group(0) for m in HASH.finditer(text)]


@pytest.mark.parametrize("path", LINKED, ids=lambda p: str(p.relative_to(ROOT)))
def test_documents_hold_no_tracker_numbers_or_commit_hashes(path):
    bad = [
        f"{path.relative_to(ROOT)}:{n}: {w!r}"
        for n, line in enumerate(path.read_text().splitlines(), 1)
        for w in tracker_words(line)
    ]
    assert not bad, "name the feature, not its issue or commit:\n" + "\n".join(bad)


def test_tracker_words_are_found():
    assert tracker_words("the options of issue 12, issues 3 and 4, Issue #7") == ["issue 12", "issues 3", "Issue #7"]
    assert tracker_words("measured on a91b351 and 777c2fe") == ["a91b351", "777c2fe"]
    assert tracker_words("df = 1.951219512e-2 Hz, 1000000 calls, seed 0..2147483647") == []
    assert tracker_words("[x](fmu.md#the-nonlinear-model) deadbeef00, colour #440154") == ["deadbeef00"]


def source_files():
    """Every tracked source, script and document outside the third-party test data."""
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    keep = (".rs", ".py", ".pyi", ".sh", ".md", ".toml", ".c", ".h", ".txt")
    return [ROOT / p for p in out.splitlines()
            if p.endswith(keep) and not p.startswith("tests/data/") and p != "tests/python/test_docs.py"]


def test_code_holds_no_tracker_numbers():
    """The code, tests, scripts and ARCHITECTURE name features by what they are, too."""
    files = source_files()
    assert len(files) > 100, len(files)
    bad = [
        f"{path.relative_to(ROOT)}:{n}: {m.group(0)!r}"
        for path in files
        for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1)
        for m in TRACKER.finditer(line)
    ]
    assert not bad, "name the feature, not its issue:\n" + "\n".join(bad)
