#!/usr/bin/python3
"""Run the command lines of the documentation as a new user would paste them.

Extracts every fenced block marked ```sh from the given Markdown files (blocks marked ```text,
```json, ... are notation or data, not commands) and runs its command lines in order, with
bash, in a fresh folder laid out like a fresh clone: build/apps/partsynth/partsynth is the built
binary (so `B=build/apps/partsynth/partsynth` works as written), build/python the Python module
built beside it (when it is), docs/, web/ and examples/ are the source tree's, and ../shared/datasets is the real-data folder when there is one. Each Markdown file gets
its own fresh folder. A line continued with a trailing backslash, and a here-document, are one
command; variable assignments (B=...) carry over to the following lines.

Skipped, with the reason printed: `make ...` lines (they install packages and build; this test
runs on the binary that is built), `serve` lines (they wait for a browser), and, when the
datasets folder is absent, the lines that read ../shared/datasets and every later line that uses
a file one of those lines would have written.

Exits 1 when a command exits non-zero (its output is printed), 2 on bad arguments.
"""

import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import time

ASSIGNMENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*=\S*$")
HEREDOC = re.compile(r"<<-?\s*'?\"?([A-Za-z_][A-Za-z0-9_]*)'?\"?")


def sh_blocks(markdown):
    """The bodies of the ```sh blocks of a Markdown text, as lists of (line number, line)."""
    blocks, body, fence, runnable = [], [], None, False
    for number, line in enumerate(markdown.splitlines(), 1):
        stripped = line.strip()
        if fence is None:
            m = re.match(r"^(```+|~~~+)\s*([A-Za-z0-9_+-]*)", stripped)
            if m:
                fence, runnable, body = m.group(1), m.group(2) in ("sh", "bash", "shell"), []
            continue
        if stripped.startswith(fence) and not stripped.strip(fence[0]):
            if runnable:
                blocks.append(body)
            fence = None
            continue
        body.append((number, line))
    return blocks


def commands(block):
    """Logical command lines of a block: continuations joined, here-documents kept whole."""
    out, i = [], 0
    while i < len(block):
        number, line = block[i]
        text = line
        i += 1
        while text.rstrip().endswith("\\") and i < len(block):
            text = text.rstrip()[:-1] + " " + block[i][1].strip()
            i += 1
        m = HEREDOC.search(text)
        if m:
            end = m.group(1)
            while i < len(block):
                text += "\n" + block[i][1]
                i += 1
                if block[i - 1][1].strip() == end:
                    break
        if text.strip() and not text.strip().startswith("#"):
            out.append((number, text))
    return out


def strip_comment(command):
    """The command without a trailing `# comment` (outside quotes), for skip decisions."""
    try:
        lexer = shlex.shlex(command.split("\n")[0], posix=True, punctuation_chars=False)
        lexer.whitespace_split = True
        lexer.commenters = "#"
        return list(lexer)
    except ValueError:
        return command.split()


def outputs(words):
    """Files a command line writes: the values of -o / --output / --plot and `> FILE`, the
    folders of `mkdir` and the targets of `cp` / `mv` / `ln`, in every command of the line."""
    out, segment = [], []
    for w in words + ["&&"]:
        if w not in ("&&", "||", ";", "|"):
            segment.append(w)
            continue
        for k, x in enumerate(segment[:-1]):
            if x in ("-o", "--output", "--plot", ">"):
                out.append(segment[k + 1].rstrip("/"))
        if segment and segment[0] == "mkdir":
            out += [x.rstrip("/") for x in segment[1:] if not x.startswith("-")]
        if segment and segment[0] in ("cp", "mv", "ln") and len(segment) > 2:
            out.append(segment[-1].rstrip("/"))
        segment = []
    return out


def lay_out(folder, binary, source, datasets):
    """A fresh folder that looks like a fresh clone after `make build` (see the module doc)."""
    if os.path.exists(folder):
        shutil.rmtree(folder)
    clone = os.path.join(folder, "clone")
    os.makedirs(os.path.join(clone, "build", "apps", "partsynth"))
    os.symlink(os.path.abspath(binary), os.path.join(clone, "build", "apps", "partsynth", "partsynth"))
    for name in ("docs", "web", "examples"):
        os.symlink(os.path.join(os.path.abspath(source), name), os.path.join(clone, name))
    # The Python module of the same build (build/python/partsynth), for `PYTHONPATH=build/python`.
    python = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(binary)))), "python")
    if os.path.isdir(os.path.join(python, "partsynth")):
        os.symlink(python, os.path.join(clone, "build", "python"))
    have_datasets = bool(datasets) and os.path.isdir(datasets)
    if have_datasets:
        os.makedirs(os.path.join(folder, "shared"))
        os.symlink(os.path.abspath(datasets), os.path.join(folder, "shared", "datasets"))
    return clone, have_datasets


def run_file(markdown_path, folder, binary, source, datasets, timeout):
    """Run one Markdown file's commands; returns (ran, skipped, failed)."""
    with open(markdown_path, encoding="utf-8") as f:
        blocks = sh_blocks(f.read())
    name = os.path.relpath(markdown_path, source)
    clone, have_datasets = lay_out(folder, binary, source, datasets)
    assignments, missing = [], set()
    ran = skipped = failed = 0
    for block in blocks:
        for number, command in commands(block):
            where = f"{name}:{number}"
            words = strip_comment(command)
            if ASSIGNMENT.match(command.strip().split("#")[0].strip()):
                assignments.append(command.strip().split("#")[0].strip())
                continue
            reason = None
            if words and words[0] == "make":
                reason = "a make line (installs and builds; this test runs the built binary)"
            elif "serve" in words:
                reason = "a serve line (waits for a browser)"
            elif "PYTHONPATH=build/python" in words and not os.path.isdir(os.path.join(clone, "build", "python")):
                reason = "needs the Python module, which this build has not built"
            elif not have_datasets and any("../shared/datasets" in w for w in words):
                reason = "reads ../shared/datasets, which is absent here"
            elif any(w.rstrip("/") in missing for w in words):
                reason = "uses a file that a skipped line writes"
            if reason:
                print(f"SKIP {where}: {command.splitlines()[0]}\n     ({reason})", flush=True)
                missing.update(outputs(words))
                skipped += 1
                continue
            script = "set -eo pipefail\n" + "\n".join(assignments) + "\n" + command + "\n"
            start = time.monotonic()
            try:
                r = subprocess.run(["bash", "-c", script], cwd=clone, stdin=subprocess.DEVNULL,
                                   capture_output=True, text=True, timeout=timeout)
                code, out, err = r.returncode, r.stdout, r.stderr
            except subprocess.TimeoutExpired as e:
                code, out, err = "timeout", e.stdout or "", e.stderr or ""
                out = out.decode() if isinstance(out, bytes) else out
                err = err.decode() if isinstance(err, bytes) else err
            seconds = time.monotonic() - start
            ran += 1
            if code == 0:
                print(f"ok   {where} ({seconds:.1f} s): {command.splitlines()[0]}", flush=True)
            else:
                failed += 1
                print(f"FAIL {where} (exit {code}, {seconds:.1f} s): {command}", flush=True)
                print("---- stdout\n" + out[-4000:] + "\n---- stderr\n" + err[-4000:], flush=True)
    return ran, skipped, failed


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--binary", required=True, help="the built partsynth")
    p.add_argument("--source", required=True, help="the source tree (its docs/ and web/)")
    p.add_argument("--datasets", default="",
                   help="the real-data folder (../shared/datasets; $PARTSYNTH_DATASETS overrides)")
    p.add_argument("--work", required=True, help="scratch folder (replaced)")
    p.add_argument("--timeout", type=float, default=300, help="seconds per command")
    p.add_argument("markdown", nargs="+", help="Markdown files, relative to --source")
    a = p.parse_args()
    a.datasets = os.environ.get("PARTSYNTH_DATASETS") or a.datasets  # as the other tests
    if not os.access(a.binary, os.X_OK):
        print(f"error: {a.binary}: not an executable (build the partsynth target)", file=sys.stderr)
        return 2
    if a.datasets and not os.path.isdir(a.datasets):
        print(f"note: datasets folder {a.datasets} is absent: the lines that read it are skipped")
    total = [0, 0, 0]
    for k, md in enumerate(a.markdown):
        path = os.path.join(a.source, md)
        if not os.path.isfile(path):
            print(f"error: {path}: no such file", file=sys.stderr)
            return 2
        counts = run_file(path, os.path.join(a.work, f"{k}-{os.path.basename(md)}"), a.binary,
                          a.source, a.datasets, a.timeout)
        total = [t + c for t, c in zip(total, counts)]
    ran, skipped, failed = total
    print(f"documented commands: {ran - failed} passed, {failed} failed, {skipped} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
