#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""hostile_archives.py DRUMSIM MAKE_ZIP_FIXTURES WORKDIR: the archive cases too big to commit,
made here (standard library only), each run through `drumsim info`:
- a sparse file of 2 GiB whose end record declares a central directory of all but 122 of its
  bytes: refused with a one-line message, and without reading that much (drumsim read and held
  the whole declared central directory, 2 GiB of memory; the bound below is a tenth of that);
- a FIFO in the place of an .fmu: refused at once (drumsim opened it and blocked for ever);
- 65539 entries without zip64 records, the count written modulo 65536 as Info-ZIP does: read
  (libzip reads them all; drumsim refused the archive)."""
import os
import resource
import subprocess
import sys

drumsim, maker, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
failed = 0


def run(name, path, want_rc, want, timeout=60):
    global failed
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    try:
        p = subprocess.run([drumsim, "info", path], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        print(f"FAIL {name}: drumsim info did not end within {timeout} s")
        failed += 1
        return None
    rss_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    err = [l for l in p.stderr.splitlines() if not l.startswith("drumsim: warning:")]
    text = p.stdout + p.stderr
    ok = p.returncode == want_rc and want in text and (want_rc == 0 or len(err) == 1)
    if "Sanitizer" in p.stderr or "runtime error:" in p.stderr:
        ok = False
    print(f"{'ok' if ok else 'FAIL'} {name}: exit {p.returncode} (expected {want_rc}); "
          f"peak memory of the children so far {rss_kb / 1024:.0f} MB; {(err or [p.stdout.splitlines()[0]])[0][:300]}")
    if not ok:
        print(p.stdout[:2000], p.stderr[:2000])
        failed += 1
    return rss_kb if rss_kb > before else None


# 1. The declared central directory of 2 GiB.
big = os.path.join(work, "huge_cd.fmu")
size = 2 << 30
with open(big, "wb") as f:
    f.truncate(size)
    f.seek(100)
    f.write(b"PK\x01\x02")
    f.seek(size - 22)
    f.write(b"PK\x05\x06" + (0).to_bytes(4, "little") + (1).to_bytes(2, "little") * 2 +
            (size - 122).to_bytes(4, "little") + (100).to_bytes(4, "little") + bytes(2))
rss = run("declared central directory of 2 GiB", big, 2, "is not a readable zip archive")
os.remove(big)
if rss is not None and rss > 200 * 1024:
    print(f"FAIL: drumsim used {rss / 1024:.0f} MB on it, expected under 200 MB (the declared size is 2048 MB)")
    failed += 1

# 2. A FIFO.
fifo = os.path.join(work, "fifo.fmu")
if os.path.exists(fifo):
    os.remove(fifo)
os.mkfifo(fifo)
run("FIFO", fifo, 2, "neither a regular file nor a folder", timeout=20)
os.remove(fifo)

# 3. Info-ZIP's count modulo 65536.
many = os.path.join(work, "infozip_count.fmu")
subprocess.run([sys.executable, maker, "--infozip-count", many], check=True)
run("65539 entries, count modulo 65536", many, 0, "Tiny")
os.remove(many)
sys.exit(1 if failed else 0)
