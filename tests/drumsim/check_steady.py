#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""drumsim steady against facts of the steady TSS model (docs/model.md, "The steady TSS model").

  1. The low-flux least-squares angle against its closed form, computed here: s = (35 C / 2)^(2/7)
     (1 - xi^2)^(2/7) (eq. 66) has <s>_w = (35 C / 2)^(2/7) (3/4) B(1/2, 16/7), and theta is the
     fixed point of tan(theta) = mu1 + dmu <s>_w with C = C0 / sqrt(cos theta) (contracting by
     about 1e-2 a step, iterated to 1e-16): within 1e-12 rad for five widths and Q from 1e-6 to
     1e-3 m2/s (lgamma and the 17 printed digits carry ~1e-15).
  2. The Fig. 9 collapse: C depends on W only through Q / W^(5/2) (delta = mu_w / W), so with
     --collapse every width gives the same theta to a few ulp of C: within 1e-13 rad.
  3. The report's Fig. 5 collapse: C = 2 Q d / (4 I0 sqrt(g cos theta)) (delta / dmu)^(5/2) holds
     no R, so theta(Q) is the same for R = 69 mm and 144 mm: within 1e-13 rad.
  4. theta rises with Q and tends to theta1 as Q -> 0; the least-squares angle lies above the mean
     slope's (measured: the surface is steepest at the walls, where the weight is small).
  5. --display writes the same table in deg, mm and mm2/s.
  6. A failing row leaves no output file behind, and the error names W, C and 2/15.
  7. --profile: the table's angle, h odd (both definitions integrate h from the centre),
     h(R) = 0 for the mean slope (eq. 41), D = h - Y (to the rounding of the subtraction) and
     zero at the walls, where the flux Omega (R^2 - x^2) / 2 vanishes.
"""
import csv, io, math, os, subprocess, sys, tempfile

drumsim = sys.argv[1]
fails = 0


def check(ok, msg):
    global fails
    if not ok:
        fails += 1
        print("FAIL:", msg)


def steady(*args):
    r = subprocess.run([drumsim, "steady", *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("drumsim steady %s failed: %s" % (" ".join(args), r.stderr))
    return list(csv.DictReader(io.StringIO(r.stdout)))


# defaults of the model (modelDescription.xml)
R, d, I0, g, theta1, theta2, mu_w = 0.144, 0.003, 0.279, 9.81, math.radians(24.5), math.radians(40.0), 0.38 * math.tan(math.radians(24.5))
mu1, dmu = math.tan(theta1), math.tan(theta2) - math.tan(theta1)
B = math.exp(math.lgamma(0.5) + math.lgamma(16 / 7) - math.lgamma(0.5 + 16 / 7))


def lowflux_ls(W, Q):
    C0 = 2 * Q * d / (4 * I0 * math.sqrt(g)) * (mu_w / W / dmu) ** 2.5
    th = theta1
    for _ in range(200):
        C = C0 / math.sqrt(math.cos(th))
        new = math.atan(mu1 + dmu * (17.5 * C) ** (2 / 7) * 0.75 * B)
        if abs(new - th) < 1e-16:
            break
        th = new
    return new


# 1.
rows = steady("--closure", "low-flux", "--angle", "least-squares", "--flux", "1e-6:1e-3:9")
worst = max(abs(float(r["theta_least_squares"]) - lowflux_ls(float(r["W"]), float(r["Q"]))) for r in rows)
print("1. low-flux least-squares angle against the beta-function fixed point: worst %.2e rad over %d rows" % (worst, len(rows)))
check(len(rows) == 45 and worst <= 1e-12, "low-flux angle off its closed form by %.3e rad" % worst)

# 2.
rows = steady("--collapse", "0.1:300:13")
by_x = {}
for r in rows:
    by_x.setdefault(r["Q_W52"][:12], []).append(r)
spread = 0.0
for x, group in by_x.items():
    for col in ("theta_mean_slope", "theta_least_squares"):
        v = [float(r[col]) for r in group]
        spread = max(spread, max(v) - min(v))
print("2. collapse on %d values of Q/W^(5/2), 5 widths: largest spread of theta %.2e rad" % (len(by_x), spread))
check(len(by_x) == 13 and all(len(g) == 5 for g in by_x.values()), "the collapse table is not 13 x 5")
check(spread <= 1e-13, "widths do not collapse on Q/W^(5/2): spread %.3e rad" % spread)

# 3.
a = steady("--width", "56mm", "--flux", "1e-5:1e-2:7")
b = steady("--width", "56mm", "--flux", "1e-5:1e-2:7", "--set", "R=69mm")
dr = max(abs(float(x[c]) - float(y[c])) for x, y in zip(a, b) for c in ("theta_mean_slope", "theta_least_squares"))
print("3. R = 144 mm against 69 mm at the same Q: largest difference %.2e rad" % dr)
check(dr <= 1e-13, "theta(Q) depends on R: %.3e rad" % dr)
check(all(abs(float(x["Omega"]) * 0.144 ** 2 - float(y["Omega"]) * 0.069 ** 2) < 1e-15 for x, y in zip(a, b)),
      "Omega R^2 / 2 is not Q for both radii")

# 4.
rows = steady("--flux", "1e-9:1e-2:15")
for W in sorted({r["W"] for r in rows}):
    th = [(float(r["theta_mean_slope"]), float(r["theta_least_squares"])) for r in rows if r["W"] == W]
    check(all(th[i + 1][0] > th[i][0] and th[i + 1][1] > th[i][1] for i in range(len(th) - 1)),
          "W = %s: theta does not rise with Q" % W)
    check(all(ls > ms for ms, ls in th), "W = %s: least-squares angle not above the mean slope's" % W)
    check(0 < th[0][0] - theta1 < 0.01, "W = %s: theta at Q = 1e-9 m2/s is %.6f deg, not just above theta1" % (W, math.degrees(th[0][0])))
print("4. theta rises with Q for 5 widths; at Q = 1e-9 m2/s it is %.4f deg (theta1 = 24.5)" % math.degrees(float(rows[0]["theta_mean_slope"])))

# 5.
si = steady("--width", "31mm", "--flux", "300mm2/s")
dp = steady("--width", "31mm", "--flux", "300mm2/s", "--display")
s, t = si[0], dp[0]
check(abs(float(t["W [mm]"]) - 31) < 1e-12 and abs(float(t["Q [mm2/s]"]) - 300) < 1e-9, "display W or Q wrong: %s" % t)
check(abs(float(t["theta_least_squares [deg]"]) - math.degrees(float(s["theta_least_squares"]))) < 1e-12, "display theta wrong")
check(abs(float(t["Q_W52 [mm^-1/2 s^-1]"]) - 300 / 31 ** 2.5) < 1e-12, "display Q/W^(5/2) wrong")
print("5. --display: W = %s mm, Q = %s mm2/s, theta = %s deg" % (t["W [mm]"], t["Q [mm2/s]"], t["theta_least_squares [deg]"]))

# 6.
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "out.csv")
    r = subprocess.run([drumsim, "steady", "--width", "110mm,17mm", "--flux", "0.1", "--output-file", path],
                       capture_output=True, text=True)
    print("6. exit %d: %s" % (r.returncode, r.stderr.strip()))
    check(r.returncode == 2, "exit %d, expected 2" % r.returncode)
    check(not os.path.exists(path), "a failing table left %s behind" % path)
    check(len(r.stderr.strip().splitlines()) == 1 and "W = 0.017 m" in r.stderr and "C = " in r.stderr and "2/15" in r.stderr,
          "the error does not name W, C and the bound in one line")

# 7.
tab = steady("--width", "31mm", "--flux", "300mm2/s")[0]
for angle, col in (("mean-slope", "theta_mean_slope"), ("least-squares", "theta_least_squares")):
    pr = steady("--profile", "40", "--width", "31mm", "--flux", "300mm2/s", "--angle", angle)
    x = [float(r["x"]) for r in pr]
    h = [float(r["h"]) for r in pr]
    check(len(pr) == 41 and x[0] == -R and x[-1] == R, "profile grid wrong")
    check(all(float(r["theta"]) == float(tab[col]) for r in pr), "%s: profile theta differs from the table" % angle)
    check(all(h[i] == -h[40 - i] for i in range(41)), "%s: h is not odd" % angle)
    check(all(abs(float(r["D"]) - (float(r["h"]) - float(r["Y"]))) <= 1e-16 + 1e-15 * float(r["D"]) for r in pr),
          "%s: D != h - Y" % angle)
    check(float(pr[0]["D"]) == 0 and float(pr[-1]["D"]) == 0 and float(pr[20]["D"]) > 0, "%s: D at the walls" % angle)
    if angle == "mean-slope":
        check(abs(h[-1]) < 1e-15, "mean slope: h(R) = %g" % h[-1])
    print("7. --profile %s: theta %s rad, D(0) = %.4f mm, h(R) = %.4f mm" % (angle, pr[0]["theta"], 1e3 * float(pr[20]["D"]), 1e3 * h[-1]))
r = subprocess.run([drumsim, "steady", "--profile", "40"], capture_output=True, text=True)
check(r.returncode == 2 and "--profile needs one --width" in r.stderr, "--profile without one width is not refused")

print("check_steady: %s" % ("FAILED" if fails else "passed"))
sys.exit(1 if fails else 0)
