#!/usr/bin/env python3
"""One damped Hertz impact (docs/design.md section 1, normal part only) integrated with velocity Verlet
as the kernel does it (damping at the half-step velocity), at N steps per Hertz contact time and
100 phases of the first step. Prints the largest restitution over the phases for each e: where it
exceeds e by far, the step makes energy. Backs cMinStepsPerContact (host/run/setup_checks.h) and
docs/stability.md. Nondimensional: m* = E* = R* = v0 = 1 (the result depends on N and e only)."""
import math


def restitution(steps_per_contact, e, phase):
    m = young = radius = v0 = 1.0
    delta_max = (15 * m * v0**2 / (16 * young * math.sqrt(radius))) ** 0.4
    dt = 2.9432 * delta_max / v0 / steps_per_contact
    ln_e = math.log(e) if e < 1 else 0.0
    beta = ln_e / math.sqrt(ln_e**2 + math.pi**2)

    def force(x, v):
        if x <= 0:
            return 0.0
        stiffness = 2 * young * math.sqrt(radius * x)
        return -(4 / 3) * young * math.sqrt(radius) * x**1.5 - 2 * math.sqrt(5 / 6) * abs(beta) * math.sqrt(stiffness * m) * v

    x, v, f = -v0 * dt * phase, v0, 0.0  # x: overlap; the contact starts within the first step
    for _ in range(100000):
        half = v + 0.5 * dt * f / m
        x += dt * half
        f = force(x, half)
        v = half + 0.5 * dt * f / m
        if x < 0 and v < 0:
            break
    return -v / v0


if __name__ == "__main__":
    restitutions = (1.0, 0.5, 0.2, 0.1, 0.05, 0.01)
    print("steps_per_contact," + ",".join(f"max_e_out_at_e={e:g}" for e in restitutions))
    for n in (2.0, 2.5, 3.0, 3.25, 3.5, 3.75, 4.0, 4.5, 5.0, 6.0, 8.0, 10.0, 20.0):
        row = [max(restitution(n, e, (p + 0.01) / 100) for p in range(100)) for e in restitutions]
        print(f"{n:g}," + ",".join(f"{r:.3f}" for r in row))
