import sys, struct, math
f32 = lambda s: struct.unpack('f', struct.pack('f', float(s)))[0]
a = [l.strip().split(',') for l in open(sys.argv[1])]; b = [l.strip().split(',') for l in open(sys.argv[2])]
bad = sat = 0; first = None
# a row is compared only while no REAL has overflowed in matiec's run (DCC saturates at 3.4e38, IEC gives inf)
for k, (x, y) in enumerate(zip(a, b)):
    if any(math.isinf(float(u)) or math.isnan(float(u)) for u in x): sat = len(a) - k; break
    for u, v in zip(x, y):
        if f32(u) != f32(v):
            bad += 1; first = first if first is not None else k + 1
print("SAME" if bad == 0 and len(a) == len(b) else f"DIFF {bad} cells from row {first}", f"({len(a)} vs {len(b)} rows, {len(a[0])} columns" + (f", {sat} rows after a REAL overflow not compared)" if sat else ")"))
