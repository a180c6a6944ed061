"""Every reference in the repository points inside it.

- Each relative link of a Markdown file (inline, image or reference definition, outside code)
  names a file or folder that exists and, with #anchor, a heading of that file (GitHub's slugs).
- Each repository path named in a comment or docstring of the code (.rs, .py, .sh, .toml, .c),
  in the text of a Markdown file or in an HTML documentation page exists, and so do the line of
  `path:LINE` and the heading of `docs/spec/README.md#notation`. A repository path is a token
  that starts with a top-level folder of the repository followed by `/` (`export/fmi-export/src/legal.rs`,
  `model/unicycle-model/src/integrator/`, `tests/test_fall.py:93`, `export/model-description/*.xml`); inside a crate
  it may also be relative to the crate's folder (the nearest folder above the file that holds a
  Cargo.toml), and one that starts with `src/`, `csrc/`, `benches/`, `examples/` or `doc/` is.
  A Markdown file named without a folder must exist under that name somewhere.
- Nothing names the folder beside the repository the specification once lived in, an issue
  number or an item of a list the repository does not hold, and no test module is numbered
  after such a list.

Runs on the sources only: no FMU, no build."""

from __future__ import annotations

import ast
import fnmatch
import io
import re
import subprocess
import tokenize
import unicodedata
from functools import lru_cache
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
CODE_SUFFIXES = {".rs", ".py", ".sh", ".toml", ".c", ".h"}


def _tracked() -> list[str]:
    """Tracked files plus new ones not ignored, relative to the repository, '/'-separated."""
    try:
        out = subprocess.run(
            ["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"],
            cwd=REPO, capture_output=True, check=True,
        ).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        pytest.fail(f"cannot list the repository's files with git in {REPO}: {e}", pytrace=False)
    return sorted(p for p in out.decode().split("\0") if p and (REPO / p).is_file())


FILES = _tracked()
FILE_SET = set(FILES)
DIRS = {str(Path(f).parents[i]).replace("\\", "/") for f in FILES for i in range(len(Path(f).parents) - 1)}
TOP_DIRS = sorted({f.split("/")[0] for f in FILES if "/" in f})


def _exists(path: str) -> bool:
    """A tracked file or folder (a trailing '/' asks for a folder), or a glob matching one."""
    path = path.strip("/") if path.endswith("/") else path
    if any(c in path for c in "*?["):
        return any(fnmatch.fnmatch(f, path) for f in FILES) or any(fnmatch.fnmatch(d, path) for d in DIRS)
    return path in FILE_SET or path in DIRS


def _normalise(path: str) -> str | None:
    """'a/./b/../c' -> 'a/c'; None when it leaves the repository."""
    parts: list[str] = []
    for p in path.split("/"):
        if p in ("", "."):
            continue
        if p == "..":
            if not parts:
                return None
            parts.pop()
        else:
            parts.append(p)
    return "/".join(parts) + ("/" if path.endswith("/") and parts else "")


@lru_cache(maxsize=None)
def _lines(path: str) -> list[str]:
    return (REPO / path).read_text(encoding="utf-8").splitlines()


# --------------------------------------------------------------------------------------------
# Markdown: links, headings and their slugs

FENCE = re.compile(r"^\s*(```|~~~)")
INLINE_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REF_DEF = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
CODE_SPAN = re.compile(r"(`+)(.+?)\1")
LINK_TARGET = re.compile(r"\]\([^)]*\)|^\s{0,3}\[[^\]]+\]:.*$")
HEADING = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")


def _prose_lines(path: str) -> list[tuple[int, str]]:
    """(line number, text) of a Markdown file outside fenced code blocks."""
    out, fenced = [], False
    for n, line in enumerate(_lines(path), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            out.append((n, line))
    return out


def github_slug(heading: str) -> str:
    """GitHub's anchor for a heading's text: markup dropped, lower case, punctuation other than
    '-' and '_' removed, each space a '-'."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # links: their text
    text = re.sub(r"<[^>]+>", "", text)  # inline HTML
    text = text.replace("`", "").replace("*", "")
    text = text.strip().lower()
    kept = "".join(
        c for c in text
        if c in " -_" or unicodedata.category(c)[0] in "LNM"
    )
    return kept.replace(" ", "-")


@lru_cache(maxsize=None)
def anchors(path: str) -> frozenset[str]:
    """Every anchor GitHub gives the headings of a Markdown file (repeats get -1, -2, ...)."""
    seen: dict[str, int] = {}
    out = set()
    for _, line in _prose_lines(path):
        m = HEADING.match(line)
        if not m:
            continue
        slug = github_slug(m.group(2))
        if slug in seen:
            seen[slug] += 1
            out.add(f"{slug}-{seen[slug]}")
        else:
            seen[slug] = 0
            out.add(slug)
    return frozenset(out)


def markdown_links(path: str) -> list[tuple[int, str]]:
    """(line, target) of every inline link, image and reference definition outside code."""
    out = []
    for n, line in _prose_lines(path):
        text = CODE_SPAN.sub("", line)
        out += [(n, m.group(1)) for m in INLINE_LINK.finditer(text)]
        m = REF_DEF.match(text)
        if m:
            out.append((n, m.group(1)))
    return out


def check_link(md: str, target: str) -> str | None:
    """Why a link of `md` is broken, or None."""
    if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target):
        return None  # https:, mailto:, ...: not a repository path
    file_part, _, anchor = target.partition("#")
    if file_part.startswith("/"):
        return "absolute path (a clone has it elsewhere or not at all)"
    if file_part:
        resolved = _normalise(str(Path(md).parent / file_part).replace("\\", "/"))
        if resolved is None:
            return "leaves the repository"
        if not _exists(resolved):
            return f"{resolved} does not exist"
    else:
        resolved = md
    if anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
        return f"{resolved} has no heading with anchor #{anchor}"
    return None


# --------------------------------------------------------------------------------------------
# Comments of the code


RAW_STRING = re.compile(r'b?r(#*)"')


def _rust_c_comments(text: str, rust: bool) -> list[tuple[int, str]]:
    """(line, text) of every // and /* */ comment, skipping string and char literals (and, in
    Rust, raw strings; Rust block comments nest)."""
    out: list[tuple[int, str]] = []
    i, n, line = 0, len(text), 1
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append((line, text[i + 2:j]))
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j) and rust:
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            for k, part in enumerate(text[i + 2:j - 2].split("\n")):
                out.append((line + k, part))
            line += text.count("\n", i, j)
            i = j
        elif rust and c in "rb" and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")) \
                and RAW_STRING.match(text, i):
            m = RAW_STRING.match(text, i)
            end = text.find('"' + m.group(1), m.end())
            end = n if end < 0 else end + 1 + len(m.group(1))
            line += text.count("\n", i, end)
            i = end
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            line += text.count("\n", i, j)
            i = j + 1
        elif c == "'":
            # A char literal ('x', '\n', '\u{1F600}', '"'); otherwise a lifetime or label.
            m = re.match(r"'(\\(u\{[0-9a-fA-F]+\}|x[0-9a-fA-F]{2}|.)|[^\\'\n])'", text[i:])
            i += m.end() if m else 1
        else:
            i += 1
    return out


def _hash_comments(text: str) -> list[tuple[int, str]]:
    """(line, text) of '#' comments of a shell script or TOML file, outside quotes."""
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        quote = None
        for k, c in enumerate(line):
            if quote:
                if c == quote:
                    quote = None
                elif c == "\\" and quote == '"':
                    continue
            elif c in "'\"":
                quote = c
            elif c == "#" and (k == 0 or line[k - 1] in " \t;(") and not line[:k].endswith("$"):
                out.append((n, line[k + 1:]))
                break
    return out


def _python_comments(text: str) -> list[tuple[int, str]]:
    """(line, text) of '#' comments and of every docstring (module, class, function)."""
    out = [
        (tok.start[0], tok.string[1:])
        for tok in tokenize.generate_tokens(io.StringIO(text).readline)
        if tok.type == tokenize.COMMENT
    ]
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                start = body[0].lineno
                out += [(start + k, part) for k, part in enumerate(body[0].value.value.split("\n"))]
    return out


@lru_cache(maxsize=None)
def comments(path: str) -> tuple[tuple[int, str], ...]:
    """The comment text of a code file, or the text of a document outside its fenced code, by
    line."""
    text = (REPO / path).read_text(encoding="utf-8")
    suffix = Path(path).suffix
    if suffix == ".rs":
        found = _rust_c_comments(text, rust=True)
    elif suffix in (".c", ".h"):
        found = _rust_c_comments(text, rust=False)
    elif suffix == ".py":
        found = _python_comments(text)
    elif suffix == ".md":
        # Link targets are checked as links, relative to the file.
        found = [(n, LINK_TARGET.sub("]", line)) for n, line in _prose_lines(path)]
    elif suffix == ".html":
        found = list(enumerate(text.splitlines(), 1))
    else:
        found = _hash_comments(text)
    return tuple(found)


# Folders a crate has of its own: a path starting with one is relative to the crate.
CRATE_DIRS = ("src", "csrc", "benches", "examples", "doc")


def path_pattern(tops: list[str]) -> re.Pattern:
    alternatives = "|".join(re.escape(t) for t in sorted(tops, key=len, reverse=True))
    return re.compile(
        rf"(?<![\w./\-~:$@<])((?:{alternatives})/[\w.\-*/]*)(?:#([\w\-]+))?(?::(\d+)(?:-(\d+))?)?"
    )


PATH = path_pattern(TOP_DIRS)
CRATE_PATH = path_pattern([d for d in CRATE_DIRS if d not in TOP_DIRS])


def _crate_root(path: str) -> str | None:
    for parent in Path(path).parents:
        p = str(parent).replace("\\", "/")
        if p != "." and f"{p}/Cargo.toml" in FILE_SET:
            return p
    return None


def check_path(source: str, token: str, anchor: str | None = None, first: str | None = None,
               last: str | None = None) -> str | None:
    """Why the repository path `token` (optionally with a Markdown heading's `anchor`, or lines
    first..last) named in `source` is broken, or None."""
    token = token.rstrip(".")
    root = _crate_root(source)
    if token.split("/")[0] in CRATE_DIRS and token.split("/")[0] not in TOP_DIRS:
        if root is None:
            return None  # not in a crate: a folder of something else
        candidates = [f"{root}/{token}"]
    else:
        candidates = [token] + ([f"{root}/{token}"] if root else [])
    found = next((c for c in candidates if _exists(c)), None)
    if found is None:
        return f"{candidates[0]} does not exist"
    if anchor and found.endswith(".md") and anchor not in anchors(found):
        return f"{found} has no heading with anchor #{anchor}"
    if first and (REPO / found).is_file():
        count = len(_lines(found))
        for number in (first, last):
            if number and not 1 <= int(number) <= count:
                return f"{found} has {count} lines, no line {number}"
    return None


# A Markdown file named without a folder ("see models.md"): some tracked file must have that name.
BARE_MD = re.compile(r"(?<![\w./\-])([\w\-]+\.md)\b")
BASENAMES = {Path(f).name for f in FILES}


def broken_references() -> list[str]:
    """'file:line: reference: why' for every broken reference of the repository."""
    broken = []
    for f in FILES:
        suffix = Path(f).suffix
        if suffix == ".md":
            for n, target in markdown_links(f):
                why = check_link(f, target)
                if why:
                    broken.append(f"{f}:{n}: link ({target}): {why}")
        if suffix in CODE_SUFFIXES or suffix in (".md", ".html"):
            for n, text in comments(f):
                for m in [*PATH.finditer(text), *CRATE_PATH.finditer(text)]:
                    why = check_path(f, *m.groups())
                    if why:
                        broken.append(f"{f}:{n}: path {m.group(0)}: {why}")
                for m in BARE_MD.finditer(text):
                    if m.group(1) not in BASENAMES:
                        broken.append(f"{f}:{n}: file {m.group(1)}: no file of that name")
    return broken


# References that point out of the repository: a folder beside it (its name written without the
# slash here, so that this file does not match itself), or an issue or item number of a list
# the repository does not hold.
OUTSIDE = re.compile(r"\bshared[/]|\bissues? \d|\bitems? \d", re.IGNORECASE)
TEXT_SUFFIXES = CODE_SUFFIXES | {".md", ".html", ".xml", ".txt", ".json", ".yml", ".yaml", ""}


def outside_references() -> list[str]:
    """'file:line: match in: line' for every reference out of the repository in a text file."""
    out = []
    for f in FILES:
        if Path(f).suffix not in TEXT_SUFFIXES:
            continue
        try:
            lines = _lines(f)
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(lines, 1):
            for m in OUTSIDE.finditer(line):
                out.append(f"{f}:{n}: '{m.group(0)}' in: {line.strip()}")
    return out


NUMBERED_DOCSTRING = re.compile(r"^\s*\d+\.\s")


# --------------------------------------------------------------------------------------------
# The tests


def test_every_relative_link_and_repository_path_exists():
    broken = broken_references()
    assert not broken, f"{len(broken)} broken references:\n" + "\n".join(broken)


def test_nothing_points_outside_the_repository():
    found = outside_references()
    assert not found, f"{len(found)} references outside the repository:\n" + "\n".join(found)


def test_test_modules_are_not_numbered_after_an_outside_list():
    numbered = []
    for f in FILES:
        if f.startswith("tests/") and f.endswith(".py"):
            doc = ast.get_docstring(ast.parse((REPO / f).read_text(encoding="utf-8"))) or ""
            if NUMBERED_DOCSTRING.match(doc):
                numbered.append(f"{f}: {doc.splitlines()[0]}")
    assert not numbered, "docstrings numbered after a list not in the repository:\n" + "\n".join(numbered)


# The checker itself, on made-up input: each broken kind is found, each good one passes.


def test_github_slugs():
    assert github_slug("The FMUs") == "the-fmus"
    assert github_slug("Run the whole system from an SSP file") == "run-the-whole-system-from-an-ssp-file"
    assert github_slug("Motors (voltage strategy, eqs. 9–13)") == "motors-voltage-strategy-eqs-913"
    assert github_slug("`fmi2DoStep` and fall_angle") == "fmi2dostep-and-fall_angle"
    assert github_slug("Robustness study (Monte Carlo on Dask)") == "robustness-study-monte-carlo-on-dask"
    assert github_slug("Ξ and β: the angles") == "ξ-and-β-the-angles"


def test_checker_finds_what_is_broken():
    assert check_link("README.md", "docs/study.md") is None
    assert check_link("docs/study.md", "../README.md#the-fmus") is None
    assert check_link("README.md", "docs/") is None
    assert check_link("README.md", "https://example.org/x") is None
    assert check_link("README.md", "docs/nothing.md") == "docs/nothing.md does not exist"
    assert check_link("README.md", "README.md#no-such-heading") == "README.md has no heading with anchor #no-such-heading"
    assert check_link("docs/study.md", "../../outside.md") == "leaves the repository"
    assert check_path("export/fmi-export/src/lib.rs", "export/fmi-export/src/legal.rs") is None
    assert check_path("x.rs", "docs/spec/motors.md", "voltage-strategy-actuation--2") is None
    assert check_path("x.rs", "docs/spec/motors.md", "nothing") == (
        "docs/spec/motors.md has no heading with anchor #nothing")
    assert check_path("tests/conformance/tests/x.rs", "src/bin/hostile_handles.rs") is None
    assert check_path("import/cosim-master/README.md", "src/fmu/nothing.rs") == "import/cosim-master/src/fmu/nothing.rs does not exist"
    assert check_path("export/fmi-export/src/lib.rs", "model/unicycle-model/src/integrator/") is None
    assert check_path("export/fmi-export/src/lib.rs", "export/model-description/*.xml") is None
    assert check_path("export/fmi-export/src/lib.rs", "import/cosim-master/src/fmu.rs") == "import/cosim-master/src/fmu.rs does not exist"
    assert check_path("export/unicycle-plant/src/lib.rs", "tests/fall.rs") is None  # the crate's own
    assert check_path("README.md", "tests/fall.rs") == "tests/fall.rs does not exist"
    assert check_path("x.rs", "tests/conftest.py", None, "1", "3") is None
    assert check_path("x.rs", "tests/conftest.py", None, "1", "100000") == (
        f"tests/conftest.py has {len(_lines('tests/conftest.py'))} lines, no line 100000")


def test_comment_extraction():
    code = 'let s = "not // a comment"; // see export/fmi-export/src/a.rs\n/* block\n model/unicycle-model/x.rs */ let c = \'"\';\n'
    assert _rust_c_comments(code, rust=True) == [(1, " see export/fmi-export/src/a.rs"), (2, " block"), (3, " model/unicycle-model/x.rs ")]
    raw = 'let r = r#"export/fmi-export/src/in_string.rs // no"#; // yes\n'
    assert _rust_c_comments(raw, rust=True) == [(1, " yes")]
    assert _hash_comments('echo "a # b" # c\nx=$#\n') == [(1, " c")]
    py = '"""Doc tests/a.py."""\nx = "# no"  # yes\n'
    assert sorted(_python_comments(py)) == [(1, "Doc tests/a.py."), (2, " yes")]
    text = "see export/fmi-export/src/legal.rs:12, `tests/test_fall.py`, docs/spec/README.md#notation, https://x/fmu/y, a/fmu/b."
    assert [m.group(0) for m in PATH.finditer(text)] == [
        "export/fmi-export/src/legal.rs:12", "tests/test_fall.py", "docs/spec/README.md#notation"]
    assert [m.group(1) for m in BARE_MD.finditer("models.md, docs/models.md and x-y.md.")] == ["models.md", "x-y.md"]
    # The literals are split so that this file does not match its own pattern.
    assert [m.group(0) for m in OUTSIDE.finditer("Issue" " 9, item" "s 2 and 3, ../Shared" "/spec")] == [
        "Issue" " 9", "item" "s 2", "Shared" "/"]
    assert not OUTSIDE.search("the issues of a shared library, an item")
