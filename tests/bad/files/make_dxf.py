"""Writes an ASCII DXF plan for the bad-input cases: make_dxf.py OUT ENTITY ... Each ENTITY is
"KIND LAYER VALUES...", the values written as given (so "nan" stays "nan"):
  LINE L x1 y1 x2 y2 | CIRCLE L cx cy r | ARC L cx cy r a1 a2 | LWPOLYLINE L x,y[,bulge] ...
"N*ENTITY" writes N copies. The header says $INSUNITS 2 (feet). Line numbers: the header takes lines 1-10, ENTITIES 11-14,
so the first entity's group 0 is line 15."""
import sys

out = sys.argv[1]
lines = ["0", "SECTION", "2", "HEADER", "9", "$INSUNITS", "70", "2", "0", "ENDSEC",
         "0", "SECTION", "2", "ENTITIES"]
specs = []
for spec in sys.argv[2:]:
    n, star, rest = spec.partition("*")
    specs += [rest] * int(n) if star else [spec]
for spec in specs:
    kind, layer, *v = spec.split()
    lines += ["0", kind, "8", layer]
    if kind == "LINE":
        lines += ["10", v[0], "20", v[1], "11", v[2], "21", v[3]]
    elif kind == "CIRCLE":
        lines += ["10", v[0], "20", v[1], "40", v[2]]
    elif kind == "ARC":
        lines += ["10", v[0], "20", v[1], "40", v[2], "50", v[3], "51", v[4]]
    elif kind == "LWPOLYLINE":
        lines += ["90", str(len(v)), "70", "0"]
        for vertex in v:
            p = vertex.split(",")
            lines += ["10", p[0], "20", p[1]] + (["42", p[2]] if len(p) > 2 else [])
    else:
        sys.exit("make_dxf.py: unknown entity " + kind)
lines += ["0", "ENDSEC", "0", "EOF"]
with open(out, "w") as f:
    f.write("\n".join(lines) + "\n")
