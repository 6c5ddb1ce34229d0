#!/usr/bin/env python3
# Writes berths/container-nylon.toml and berths/container-nylon-steel.toml: the 294 m container
# ship of vessels/container-294 at a quay in 15.2 m of water, 10 lines and a row of 8 fenders
# (docs/mooring.md, "The berth example"). Usage: generate_container_berths.py BERTHS_DIR
#
# The load-extension curves are generic, for illustration (not a manufacturer's data):
# - nylon: tension / MBL against strain, stiffening as fibre lines do, 25 % strain at the MBL;
# - nylon-steel: a steel wire (EA 1.2e8 N) with an 11 m nylon tail. In series the strain of the
#   whole line at tension T is (11 / L) e_nylon(T) + (1 - 11 / L) T / EA, so each line's curve
#   depends on its length.
import math, sys

MBL_KN = 1500.0
NYLON_STRAIN = [0.0, 0.05, 0.10, 0.15, 0.20, 0.25]
NYLON_FRACTION = [0.0, 0.08, 0.22, 0.42, 0.68, 1.0]
STEEL_EA_N = 1.2e8
TAIL_M = 11.0
PRETENSION_KN = 50.0

# name, fairlead (body frame: x forward from midship, y to port, z up from the waterline),
# bollard (earth frame, same origin; the quay on the starboard side, its face at y = -18.1 m).
LINES = [
    ("head_1", (140.0, -13.0, 10.0), (190.0, -26.0, 3.0)),
    ("head_2", (136.0, -14.0, 10.0), (182.0, -26.0, 3.0)),
    ("bow_breast_1", (120.0, -15.0, 10.0), (122.0, -45.0, 3.0)),
    ("bow_breast_2", (112.0, -15.5, 10.0), (114.0, -45.0, 3.0)),
    ("fwd_spring", (60.0, -16.1, 10.0), (12.0, -26.0, 3.0)),
    ("aft_spring", (-60.0, -16.1, 10.0), (-12.0, -26.0, 3.0)),
    ("stern_breast_1", (-112.0, -15.5, 10.0), (-114.0, -45.0, 3.0)),
    ("stern_breast_2", (-120.0, -15.0, 10.0), (-122.0, -45.0, 3.0)),
    ("stern_1", (-136.0, -14.0, 10.0), (-182.0, -26.0, 3.0)),
    ("stern_2", (-140.0, -13.0, 10.0), (-190.0, -26.0, 3.0)),
]
FENDER_X = [-105.0, -75.0, -45.0, -15.0, 15.0, 45.0, 75.0, 105.0]

def nylon_strain(t_kn):
    f = t_kn / MBL_KN
    for k in range(1, len(NYLON_FRACTION)):
        if f <= NYLON_FRACTION[k]:
            a = (f - NYLON_FRACTION[k-1]) / (NYLON_FRACTION[k] - NYLON_FRACTION[k-1])
            return NYLON_STRAIN[k-1] + a * (NYLON_STRAIN[k] - NYLON_STRAIN[k-1])
    return NYLON_STRAIN[-1]

def curve(kind, length):
    tensions = [MBL_KN * f for f in NYLON_FRACTION]
    if kind == "nylon":
        return NYLON_STRAIN[:], tensions
    tail = min(TAIL_M / length, 1.0)
    strains = [tail * nylon_strain(t) + (1 - tail) * t * 1e3 / STEEL_EA_N for t in tensions]
    return strains, tensions

def unstretched(kind, distance):
    # The length at which the line carries PRETENSION_KN at rest: strain from its curve.
    s, t = curve(kind, distance)
    for k in range(1, len(t)):
        if PRETENSION_KN <= t[k]:
            e = s[k-1] + (PRETENSION_KN - t[k-1]) / (t[k] - t[k-1]) * (s[k] - s[k-1])
            return distance / (1 + e)
    raise ValueError("pretension beyond the curve")

def write(kind, path):
    title = "nylon lines" if kind == "nylon" else "steel wires with 11 m nylon tails"
    with open(path, "w") as f:
        f.write("# The 294 m container ship of vessels/container-294 at a quay on its starboard side in 15.2 m of\n")
        f.write("# water: 10 %s (MBL %g kN, pretension %g kN) and a row of 8 fenders. Written by\n" % (title, MBL_KN, PRETENSION_KN))
        f.write("# scripts/generate_container_berths.py, whose header says where the curves come from (generic,\n")
        f.write("# for illustration). Units: m, kN; frames as in docs/formats/berth.md.\n")
        f.write('name = "container-%s"\n' % kind)
        f.write("water_depth_m = 15.2\n")
        for name, a, b in LINES:
            d = math.dist(a, b)
            s, t = curve(kind, d)
            f.write("\n[[line]]\n")
            f.write('name = "%s"\n' % name)
            f.write("fairlead_m = [%.1f, %.1f, %.1f]\n" % a)
            f.write("bollard_m = [%.1f, %.1f, %.1f]\n" % b)
            f.write("length_m = %.3f\n" % unstretched(kind, d))
            f.write("strain = [%s]\n" % ", ".join("%.5f" % x for x in s))
            f.write("tension_kn = [%s]\n" % ", ".join("%.1f" % x for x in t))
            f.write("breaking_load_kn = %g\n" % MBL_KN)
        for i, x in enumerate(FENDER_X):
            f.write("\n[[fender]]\n")
            f.write('name = "fender_%d"\n' % (i + 1))
            f.write("contact_m = [%.1f, -16.1, 0.0]\n" % x)
            f.write("normal = [0.0, 1.0, 0.0]\n")
            f.write("deflection_m = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]\n")
            f.write("force_kn = [0.0, 600.0, 1100.0, 1400.0, 1600.0, 2500.0]\n")
            f.write("friction = 0.2\n")

out = sys.argv[1]
write("nylon", out + "/container-nylon.toml")
write("nylon-steel", out + "/container-nylon-steel.toml")
