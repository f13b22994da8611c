import os, random, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from beremiz_shapes import *
def prog(seed):
    R = random.Random(seed)
    ints = [f"i{k}" for k in range(5)]; bools = [f"b{k}" for k in range(4)]; reals = [f"r{k}" for k in range(2)]
    init = {}
    for v in ints: init[v] = str(R.randint(-3, 5)) if R.random() < 0.6 else None
    for v in bools: init[v] = R.choice(["TRUE", "FALSE"]) if R.random() < 0.6 else None
    for v in reals: init[v] = R.choice(["0.0", "1.5", "-2.25"]) if R.random() < 0.6 else None
    elems = []; nid = [1]; fbs = []
    def new(): nid[0] += 1; return nid[0]
    def arg(ty, depth):
        # returns (id, formal)
        if depth < 2 and R.random() < 0.35: return expr(ty, depth + 1)
        i = new()
        if ty == "INT": e = R.choice(ints) if R.random() < 0.7 else str(R.randint(-4, 6))
        elif ty == "BOOL": e = R.choice(bools) if R.random() < 0.8 else R.choice(["TRUE", "FALSE"])
        else: e = R.choice(reals) if R.random() < 0.7 else R.choice(["0.5", "2.0", "-1.0"])
        elems.append(invar(i, e)); return (i, None)
    def blk(ty, ins, outs=("OUT",), inst=None, outf="OUT"):
        i = new(); elems.append(block(i, ty, [(f, s, sf) for f, (s, sf) in ins], list(outs), inst=inst)); return (i, outf)
    def expr(ty, depth):
        if ty == "INT":
            c = R.choice(["ADD", "SUB", "MOD", "LIMIT", "MAX", "MIN", "SEL", "CTU", "MUL"])
            if c in ("ADD", "SUB", "MAX", "MIN"): return blk(c, [("IN1", arg("INT", depth)), ("IN2", arg("INT", depth))])
            if c == "MUL": 
                i = new(); elems.append(invar(i, str(R.choice([-1, 2])))); 
                j = new(); elems.append(invar(j, "7")); m = blk("MOD", [("IN1", arg("INT", depth)), ("IN2", (j, None))])
                return blk("MUL", [("IN1", m), ("IN2", (i, None))])
            if c == "MOD":
                i = new(); elems.append(invar(i, str(R.randint(2, 9)))); return blk("MOD", [("IN1", arg("INT", depth)), ("IN2", (i, None))])
            if c == "LIMIT":
                a = new(); elems.append(invar(a, str(R.randint(-5, 0)))); b = new(); elems.append(invar(b, str(R.randint(1, 8))))
                return blk("LIMIT", [("MN", (a, None)), ("IN", arg("INT", depth)), ("MX", (b, None))])
            if c == "SEL": return blk("SEL", [("G", arg("BOOL", depth)), ("IN0", arg("INT", depth)), ("IN1", arg("INT", depth))])
            if c == "CTU":
                n = f"CTU{len(fbs)}"; fbs.append((n, "CTU"))
                p = new(); elems.append(invar(p, str(R.randint(2, 6))))
                return blk("CTU", [("CU", arg("BOOL", depth)), ("R", arg("BOOL", depth)), ("PV", (p, None))], outs=("Q", "CV"), inst=n, outf="CV")
        if ty == "BOOL":
            c = R.choice(["NOT", "AND", "OR", "XOR", "GT", "LT", "EQ", "TON", "R_TRIG", "F_TRIG", "GTR"])
            if c == "NOT": return blk("NOT", [("IN", arg("BOOL", depth))])
            if c in ("AND", "OR", "XOR"): return blk(c, [("IN1", arg("BOOL", depth)), ("IN2", arg("BOOL", depth))])
            if c in ("GT", "LT", "EQ"): return blk(c, [("IN1", arg("INT", depth)), ("IN2", arg("INT", depth))])
            if c == "GTR": return blk("GT", [("IN1", arg("REAL", depth)), ("IN2", arg("REAL", depth))])
            if c == "TON":
                n = f"TON{len(fbs)}"; fbs.append((n, "TON"))
                p = new(); elems.append(invar(p, f"T#{R.randint(0, 4) * 20}ms"))
                return blk("TON", [("IN", arg("BOOL", depth)), ("PT", (p, None))], outs=("Q", "ET"), inst=n, outf="Q")
            n = f"{c}{len(fbs)}"; fbs.append((n, c))
            return blk(c, [("CLK", arg("BOOL", depth))], outs=("Q",), inst=n, outf="Q")
        c = R.choice(["ADD", "SUB", "MUL", "SELR"])
        if c == "SELR": return blk("SEL", [("G", arg("BOOL", depth)), ("IN0", arg("REAL", depth)), ("IN1", arg("REAL", depth))])
        return blk(c, [("IN1", arg("REAL", depth)), ("IN2", arg("REAL", depth))])
    targets = ints[:] + bools[:] + reals[:]; R.shuffle(targets)
    networks = []
    for v in targets[:R.randint(5, len(targets))]:
        ty = "INT" if v[0] == "i" else "BOOL" if v[0] == "b" else "REAL"
        start = len(elems)
        if R.random() < 0.2:
            src = arg(ty, 2)
            if elems[-1].find(f"<expression>{v}</expression>") >= 0: del elems[start:]; continue
        else:
            src = expr(ty, 0)
        o = new(); elems.append(outvar(o, v, src[0], src[1]))
        networks.append(elems[start:]); del elems[start:]
    R.shuffle(networks)
    body = [e for n in networks for e in n]
    if R.random() < 0.5:  # interleave a bit more: shuffle whole file
        R.shuffle(body)
    vs = [(v, "INT" if v[0] == "i" else "BOOL" if v[0] == "b" else "REAL", init[v]) for v in ints + bools + reals] + [(n, t, None) for n, t in fbs]
    written = set(targets[:0]); 
    for n in networks:
        for e in n:
            if e.startswith('<outVariable'): written.add(e.split('<expression>')[1].split('<')[0])
    return project(vs, "\n".join(body)), [v for v in ints if v in written], [v for v in bools if v in written], [v for v in reals if v in written]
if __name__ == "__main__":
    seed = int(sys.argv[1])
    x, ints, bools, reals = prog(seed)
    open(os.path.join(sys.argv[2], f"p{seed}.xml"), "w").write(x)
    print(" ".join([f"{v}:INT" for v in ints] + [f"{v}:BOOL" for v in bools] + [f"{v}:REAL" for v in reals]))
