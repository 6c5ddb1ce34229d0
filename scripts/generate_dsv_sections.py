#!/usr/bin/env python3
# Generates vessels/dsv-80/sections.csv and vessels/dsv-110/sections.csv (docs/formats/vessel.md,
# "The DSV hulls"). Usage: generate_dsv_sections.py LPP B T OUT.csv [CB] [KIND]
# CB (default 0.70) is the block coefficient the forward waterline exponent is tuned to; KIND
# (default "offshore support vessel") names the ship in the file's header.
# Generates the DSV hull offsets (see docs/formats/vessel.md, "The shipped vessels").
import math, sys
def sigma(m):  # area coefficient of the quarter superellipse (y/b)^m + (1-zeta)^m = 1
    return math.gamma(1+1/m)**2/math.gamma(1+2/m)
STATIONS=[0,0.5,1,1.5,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,18.5,19,19.5,20]
def params(s, p_f):
    s_f, s_a, w_t = 11.5, 7.0, 0.62
    if s < s_a: w = 1-(1-w_t)*((s_a-s)/s_a)**2.0
    elif s <= s_f: w = 1.0
    else: w = 1-((s-s_f)/(20-s_f))**p_f
    m_mid = 10.0
    if s < s_a: m = 2.5 + (m_mid-2.5)*(s/s_a)**1.0
    elif s <= s_f: m = m_mid
    else: m = 2.0 + (m_mid-2.0)*(1-(s-s_f)/(20-s_f))**1.2
    rise = 0.45*((4.0-s)/4.0)**2 if s < 4.0 else 0.0   # bottom rises aft (fraction of T)
    return w, m, rise
def offsets(s, p_f, B, T, n=16):
    w, m, rise = params(s, p_f)
    b = 0.5*B*w
    h0 = rise*T
    pts=[]
    for i in range(n+1):
        t = 0.5*math.pi*(n-i)/n  # keel (t=pi/2) to waterline (t=0)
        y = b*math.cos(t)**(2/m) if b>0 else 0.0
        z = 1-math.sin(t)**(2/m)
        pts.append((h0+(T-h0)*z, y))
    pts[0]=(h0,0.0); pts[-1]=(T,b)
    return pts
def area(pts):
    # full section area: 2 * shoelace of the half polygon closed along waterline & centre line
    poly=[(0.0,pts[0][0])]+[(y,h) for h,y in pts]+[(0.0,pts[-1][0])]
    a=0
    for k in range(len(poly)):
        y1,z1=poly[k]; y2,z2=poly[(k+1)%len(poly)]
        a+=y1*z2-y2*z1
    return abs(a)
CB = float(sys.argv[5]) if len(sys.argv) > 5 else 0.70
KIND = sys.argv[6] if len(sys.argv) > 6 else "offshore support vessel"
def cb(p_f, L=80.0,B=16.2,T=4.4):
    xs=[(s-10)/20*L for s in STATIONS]
    A=[area(offsets(s,p_f,B,T)) for s in STATIONS]
    V=sum(0.5*(xs[k+1]-xs[k])*(A[k]+A[k+1]) for k in range(len(xs)-1))
    return V/(L*B*T), A[STATIONS.index(10)]/(B*T)
lo,hi=0.5,4.0
for _ in range(80):
    mid=0.5*(lo+hi)
    if cb(mid)[0] < CB: lo=mid
    else: hi=mid
p_f=0.5*(lo+hi)
print("p_f",p_f,"Cb,Cm",cb(p_f), file=sys.stderr)
L,B,T,out=float(sys.argv[1]),float(sys.argv[2]),float(sys.argv[3]),sys.argv[4]
print("Cb at these dims",cb(p_f,L,B,T),file=sys.stderr)
with open(out,"w") as f:
    f.write("# Hull offsets, %g m %s (Lpp %g m, B %g m, T %g m); generated from the\n"%(L,KIND,L,B,T))
    f.write("# section family of docs/formats/vessel.md (superellipse sections, exponent m(station)),\n")
    f.write("# waterline exponent forward p_f = %.6f tuned for Cb = %.2f. Station 0 = AP, 20 = FP.\n"%(p_f,CB))
    f.write("station,height_above_keel_m,half_breadth_m\n")
    for s in STATIONS:
        for h,y in offsets(s,p_f,B,T):
            f.write("%g,%.4f,%.4f\n"%(s,h,y))
