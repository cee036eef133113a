#!/usr/bin/env python3
"""Runs the embedding example of docs/user-guide.md (docs/examples/embed_msd.cpp, built as
docs_embed_msd) and checks each printed x(5 s) against the closed-form step response of the
mass-spring-damper m x'' + c x' + k x = F, F a unit step at t = 1 s (m = 2, c = 1)."""
import math
import re
import subprocess
import sys

out = subprocess.run([sys.argv[1]], capture_output=True, text=True, timeout=60)
if out.returncode != 0:
    sys.exit(f"docs_embed_msd exited {out.returncode}: {out.stderr}")
rows = re.findall(r"k = (\S+) N/m: x\(5 s\) = (\S+) m", out.stdout)
if [float(k) for k, _ in rows] != [25, 50, 100, 200, 400]:
    sys.exit(f"unexpected output:\n{out.stdout}")
m, c, tau = 2.0, 1.0, 4.0
for k_text, x_text in rows:
    k = float(k_text)
    wn = math.sqrt(k / m)
    zeta = c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - zeta * zeta)
    x = (1 / k) * (1 - math.exp(-zeta * wn * tau) *
                   (math.cos(wd * tau) + zeta / math.sqrt(1 - zeta * zeta) * math.sin(wd * tau)))
    if abs(float(x_text) - x) > 2e-6:
        sys.exit(f"k = {k}: x(5) = {x_text}, the closed form gives {x:.6f}")
print(f"{len(rows)} runs match the closed form")
