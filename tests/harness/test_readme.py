#!/usr/bin/env python3
"""Every command block of README.md's "Using the harness", verbatim, in a fresh copy of the
repository (issue 17, "Commands that work as written"):

  test_readme.py --source SRC --build BUILD --out DIR [--timeout-s N]

1. copies the repository (the files git tracks or would track, from the working tree, so
   uncommitted edits are tested too; every file but build/ and out/ outside a git checkout)
   into DIR/clone;
2. installs the harness from BUILD into DIR/clone/out/prefix, as tools/run-default does (it
   builds the same install set), without building again;
3. in DIR/clone, runs the README's `export PATH=...` line of the quick start, then each ```sh
   block under "## Using the harness" with bash -e -o pipefail; each must exit 0 within the
   timeout. Prints the blocks it ran;
4. then the ```python block of tools/README.md (decoding a log with the generated types), on
   the log block 3 wrote: it must exit 0 and print the log's events.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time


def copy_repo(src, dst):
    shutil.rmtree(dst, ignore_errors=True)
    g = subprocess.run(["git", "-C", src, "ls-files", "-z", "--cached", "--others",
                        "--exclude-standard"], capture_output=True)
    if g.returncode == 0:
        for rel in filter(None, g.stdout.decode().split("\0")):
            s = os.path.join(src, rel)
            if not os.path.isfile(s):
                continue  # deleted in the working tree
            d = os.path.join(dst, rel)
            os.makedirs(os.path.dirname(d), exist_ok=True)
            shutil.copy2(s, d)
    else:
        shutil.copytree(src, dst, ignore=shutil.ignore_patterns("build", "out", ".git"))


def readme_blocks(text):
    """(the quick start's export line, the ```sh blocks of "Using the harness")."""
    export = re.search(r"^export PATH=.*$", text, re.M)
    section = text.split("\n## Using the harness\n", 1)
    if len(section) != 2:
        raise SystemExit("README.md has no '## Using the harness' section")
    body = re.split(r"\n## ", section[1], maxsplit=1)[0]
    return (export.group(0) if export else None,
            re.findall(r"^```sh\n(.*?)^```", body, re.M | re.S))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--timeout-s", type=float, default=240)
    a = ap.parse_args()
    clone = os.path.join(os.path.abspath(a.out), "clone")
    copy_repo(a.source, clone)
    with open(os.path.join(clone, "README.md"), encoding="utf-8") as f:
        export, blocks = readme_blocks(f.read())
    if export is None:
        print("FAIL: the README's quick start states no 'export PATH=...' line")
        return 1
    if not blocks:
        print("FAIL: no ```sh block under 'Using the harness'")
        return 1
    inst = subprocess.run(["cmake", "--install", a.build, "--prefix",
                           os.path.join(clone, "out", "prefix")], capture_output=True, text=True)
    if inst.returncode != 0:
        print(inst.stdout + inst.stderr + "FAIL: cmake --install")
        return 1
    env = dict(os.environ)
    for k in ("OA_LCMTYPES_PYDIR", "OA_LCMTYPES_JAR"):
        env.pop(k, None)  # the installed tools must find their types themselves
    bad = []
    for i, block in enumerate(blocks, 1):
        script = "set -e -o pipefail\n" + export + "\n" + block
        print(f"--- block {i} of {len(blocks)}:\n{block}", flush=True)
        t0 = time.monotonic()
        try:
            p = subprocess.run(["bash", "-c", script], cwd=clone, env=env, capture_output=True,
                               text=True, timeout=a.timeout_s)
            rc, out = p.returncode, p.stdout + p.stderr
        except subprocess.TimeoutExpired as e:
            rc, out = "timeout", (e.stdout or b"").decode() + (e.stderr or b"").decode()
        print(out[-3000:] + f"exit {rc} after {time.monotonic() - t0:.1f} s", flush=True)
        if rc != 0:
            bad.append(f"block {i} ({block.splitlines()[0]} ...): exit {rc}")
    with open(os.path.join(clone, "tools", "README.md"), encoding="utf-8") as f:
        py = re.findall(r"^```python\n(.*?)^```", f.read(), re.M | re.S)
    if len(py) != 1:
        bad.append(f"tools/README.md: {len(py)} python blocks, expected 1")
    else:
        print(f"--- tools/README.md python block:\n{py[0]}", flush=True)
        p = subprocess.run([sys.executable, "-c", py[0]], cwd=clone, env=env,
                           capture_output=True, text=True, timeout=a.timeout_s)
        print(p.stdout[:1500] + p.stderr[-1500:] + f"exit {p.returncode}")
        if p.returncode != 0 or "harness: oa-sil" not in p.stdout or "outcome:" not in p.stdout:
            bad.append("tools/README.md python block: no events decoded")
    stray = [n for n in os.listdir(clone) if n not in
             {"fw", "sil", "tests", "tools", "out", "CMakeLists.txt", "CMakePresets.json",
              "Doxyfile", "README.md"} and not n.startswith(".")]
    if stray:
        bad.append(f"the commands wrote into the repository's root: {stray}")
    for b in bad:
        print("FAIL:", b)
    print(f"{len(blocks)} README blocks run, {len(bad)} failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
