#!/usr/bin/env bash
# Seed corpora for the fuzzers (fuzz/), generated from the built-in sample families: for each
# family one shape as OBJ (written by `partsynth sample`), PLY and GLB (`partsynth export`), OFF
# and STL (ASCII, and binary with VisCAM colours by component; converted from the OBJ here) and
# .gltf with a data: URI (converted from the GLB), its .seg,
# a label-name CSV, the sample's manifest.json, plus the example synthesis script and one
# script per operation; and for the server's request path (fuzz_server_request, which serves the
# same 2-chair sample) raw HTTP requests to every route, each step operation as a session step,
# an upload of the chair's OBJ and a painting of its labels. Nothing binary is committed.
# Usage: fuzz/make-seeds.sh PARTSYNTH_BINARY OUTPUT_FOLDER
set -euo pipefail
bin=$1
out=$2
src=$(cd "$(dirname "$0")/.." && pwd)
python=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rm -rf "$out"
mkdir -p "$out"/{off,obj,ply,stl,gltf,seg,label_csv,manifest,synth_script,server_request}

for fam in chairs vases candelabra airplanes; do
  "$bin" --quiet sample --family "$fam" --count 2 --resolution 6 --seed 3 -o "$work/$fam" >/dev/null
  "$bin" --quiet import "$work/$fam" -o "$work/$fam.psdb" >/dev/null
  shape=$(ls "$work/$fam/shapes" | grep '\.obj$' | head -1)  # not its .mtl
  shape=${shape%.obj}
  [ "$fam" = chairs ] && chair=$shape
  cp "$work/$fam/shapes/$shape.obj" "$out/obj/$fam.obj"
  cp "$work/$fam/gt/$shape.seg" "$out/seg/$fam.seg"
  cp "$work/$fam/manifest.json" "$out/manifest/$fam.json"
  "$bin" --quiet export "$work/$fam.psdb" -s "$shape" -o "$out/ply/$fam.ply" >/dev/null
  "$bin" --quiet export "$work/$fam.psdb" -s "$shape" -o "$out/gltf/$fam.glb" >/dev/null
  # OFF from the OBJ's vertices and faces (1-based "f a b c" to 0-based "3 a b c").
  awk '$1 == "v" { v[nv++] = $2 " " $3 " " $4 }
       $1 == "f" { s = NF - 1; for (i = 2; i <= NF; i++) { split($i, p, "/"); s = s " " (p[1] - 1) }
                   f[nf++] = s }
       END { print "OFF"; print nv, nf, 0; for (i = 0; i < nv; i++) print v[i];
             for (i = 0; i < nf; i++) print f[i] }' "$out/obj/$fam.obj" >"$out/off/$fam.off"
  "$python" - "$out/obj/$fam.obj" "$out/stl/$fam.stl" "$out/stl/${fam}_binary.stl" <<'PY'
import struct, sys
obj, ascii_stl, binary_stl = sys.argv[1:]
v, faces, group = [], [], 0
for line in open(obj):
    t = line.split()
    if not t: continue
    if t[0] == "v": v.append(tuple(float(x) for x in t[1:4]))
    elif t[0] in ("g", "o"): group += 1
    elif t[0] == "f":
        idx = [int(p.split("/")[0]) - 1 for p in t[1:]]
        for k in range(1, len(idx) - 1): faces.append(((idx[0], idx[k], idx[k + 1]), group))
with open(ascii_stl, "w") as f:
    f.write("solid seed\n")
    for (a, b, c), _ in faces[:400]:  # under -max_len=65536
        f.write("facet normal 0 0 0\nouter loop\n")
        for i in (a, b, c): f.write("vertex %.6g %.6g %.6g\n" % v[i])
        f.write("endloop\nendfacet\n")
    f.write("endsolid seed\n")
with open(binary_stl, "wb") as f:
    f.write(b"binary seed".ljust(80, b" ") + struct.pack("<I", len(faces)))
    for (a, b, c), g in faces:
        colour = 0x8000 | ((g * 7919) & 0x7FFF)  # bit 15: a VisCAM colour per group
        f.write(struct.pack("<12fH", 0, 0, 0, *v[a], *v[b], *v[c], colour))
PY
  "$python" - "$out/gltf/$fam.glb" "$out/gltf/$fam.gltf" "$out/manifest/$fam.json" \
      "$out/seg/$fam.seg" "$shape" "$out/label_csv/$fam.csv" <<'PY'
import base64, json, struct, sys
glb, gltf, manifest, seg, shape, csv = sys.argv[1:]
data = open(glb, "rb").read()
jlen = struct.unpack_from("<I", data, 12)[0]
doc = json.loads(data[20:20 + jlen])
blen = struct.unpack_from("<I", data, 20 + jlen)[0]
binary = data[28 + jlen:28 + jlen + blen]
doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(binary).decode()
open(gltf, "w").write(json.dumps(doc))
names = [l["name"] for l in json.load(open(manifest))["labels"]]
used = sorted({int(x) for x in open(seg).read().split() if int(x) >= 0})
with open(csv, "w") as f:
    f.write("shape,label,name\n")
    for r in used:
        f.write('%s,%d,"%s"\n' % (shape, r, names[r]))
PY
done

# Small hand-made variants the samples do not produce: ascii and big-endian PLY, OFF with colors.
cat >"$out/ply/ascii.ply" <<'PLY'
ply
format ascii 1.0
comment partsynth-label 0 seat
element vertex 4
property float x
property float y
property float z
element face 4
property list uchar int vertex_indices
property int label
property int component
end_header
0 0 0
1 0 0
0 1 0
0 0 1
3 0 2 1 0 0
3 0 1 3 0 0
3 0 3 2 -1 1
3 1 2 3 -1 1
PLY
"$python" - "$out/ply/big_endian.ply" <<'PY'
import struct, sys
head = (b"ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\n"
        b"property double y\nproperty double z\nelement face 1\n"
        b"property list uchar uint vertex_indices\nproperty short label\nend_header\n")
body = struct.pack(">9d", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack(">B3Ih", 3, 0, 1, 2, 0)
open(sys.argv[1], "wb").write(head + body)
PY
printf 'COFF\n# a comment\n4 2 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n0 1 0 1 0 0 1\n1 1 0 1 0 0 1\n4 0 1 3 2\n3 0 1 2\n' \
    >"$out/off/quad_colors.off"

cp "$src"/docs/examples/*.json "$out/synth_script/"
ops='{"op": "select_shape", "shape": "chairs_0001"}
{"op": "select_edge", "edge": [0, 1]}
{"op": "set_parameters", "values": [0.5, 0.25], "delta": [0.1]}
{"op": "gizmo", "translate": [1, 2, 3], "rotate": {"axis": [0, 1, 0], "degrees": 30}, "scale": 1.5}
{"op": "gizmo", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
{"op": "best_fit", "all_relations": false, "omega": 1.5, "k": 3, "exclude_self": false}
{"op": "copy_part", "part": "last", "to": "seat", "translate": [0, 0.1, 0], "label": "arm"}
{"op": "relabel_part", "part": 2, "label": "back"}
{"op": "delete_edge", "edge": "legs:seat"}
{"op": "delete_part", "part": "legs"}
{"op": "exchange", "shape": "chairs_0002", "donor_edge": 1, "replace_symmetric": true, "scale": "fit"}
{"op": "undo", "count": 2}
{"op": "redo"}
{"op": "export", "path": "out.glb"}'
i=0
while IFS= read -r step; do
  printf '{"version": 1, "steps": [%s]}\n' "$step" >"$out/synth_script/op_$i.json"
  i=$((i + 1))
done <<<"$ops"
# Raw requests to `partsynth serve` (fuzz/fuzz_server_request.cpp: token, Host 127.0.0.1:8080,
# SESSION = a fresh session's id).
"$python" - "$out/server_request" "$chair" "$out/obj/chairs.obj" "$out/seg/chairs.seg" \
    "$out/synth_script" <<'PY'
import glob, json, os, sys
out, chair, obj, seg, scripts = sys.argv[1:]
auth = "Host: 127.0.0.1:8080\r\nAuthorization: Bearer fuzz-access-token-0123456789\r\n"
def req(method, path, body=b"", ctype="application/json", extra=""):
    if isinstance(body, str): body = body.encode()
    head = method + " " + path + " HTTP/1.1\r\n" + auth + extra
    if body or method in ("POST", "PUT"):
        head += "Content-Type: " + ctype + "\r\nContent-Length: %d\r\n" % len(body)
    return head.encode() + b"\r\n" + body
seeds = {
    "collection": req("GET", "/api/collection"),
    "mesh": req("GET", "/api/shapes/0/mesh"),
    "features": req("GET", "/api/shapes/1/features?feature=agd&format=json"),
    "options": req("GET", "/api/coanalysis/options"),
    "session_new": req("POST", "/api/sessions", "{}"),
    "session_state": req("GET", "/api/sessions/SESSION"),
    "session_mesh": req("GET", "/api/sessions/SESSION/mesh", extra="X-Preview-Mesh: 0,1\r\n"),
    "session_export": req("GET", "/api/sessions/SESSION/export?format=glb"),
    "label_new": req("POST", "/api/labels", '{"name": "armrest"}'),
    "labels_paint": req("PUT", "/api/shapes/0/labels",
                        json.dumps({"labels": [int(x) for x in open(seg).read().split()]})),
    "upload": req("POST", "/api/shapes?name=uploaded&format=obj", open(obj, "rb").read(),
                  "application/octet-stream"),
    "delete": req("DELETE", "/api/shapes/1"),
    "job_analyze": req("POST", "/api/jobs", '{"kind": "analyze"}'),
    "job_coanalyze": req("POST", "/api/jobs", '{"kind": "coanalyze", "segments": 4, '
                         '"clusters": 2, "weights": {"agd": 1, "sdf": 0.5}}'),
    "job_status": req("GET", "/api/jobs/0123abcd"),
    "job_cancel": req("DELETE", "/api/jobs/0123abcd"),
    "static": req("GET", "/index.html"),
    "traversal": req("GET", "/../../etc/passwd"),
    "no_token": b"GET /api/collection HTTP/1.1\r\nHost: 127.0.0.1:8080\r\n\r\n",
    "other_host": b"GET / HTTP/1.1\r\nHost: evil.example:8080\r\n\r\n",
    "cross_origin": req("POST", "/api/labels", '{"name": "x"}', extra="Origin: http://evil.example\r\n"),
    "text_plain": req("POST", "/api/sessions", "{}", "text/plain"),
    "token_header": b"GET /api/collection HTTP/1.1\r\nHost: localhost:8080\r\n"
                    b"X-Partsynth-Token: fuzz-access-token-0123456789\r\n\r\n",
    "chunked": (("POST /api/sessions/SESSION/steps HTTP/1.1\r\n" + auth +
                 "Content-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n") +
                "".join("%x\r\n%s\r\n" % (len(c), c) for c in
                        ['{"op": "select_shape", "s', 'hape": "%s"}' % chair]) + "0\r\n\r\n").encode(),
    "expect_continue": req("POST", "/api/sessions", "{}", extra="Expect: 100-continue\r\n"),
    "keep_alive": req("POST", "/api/sessions/SESSION/steps",
                      '{"op": "select_shape", "shape": "%s"}' % chair) +
                  req("GET", "/api/sessions/SESSION") + req("GET", "/api/sessions/SESSION/mesh"),
}
for name, body in seeds.items():
    open(os.path.join(out, name + ".http"), "wb").write(body)
# Every script seed as the steps of a session that first selects the sample's chair.
for path in sorted(glob.glob(os.path.join(scripts, "*.json"))):
    doc = json.load(open(path))
    steps = [s for s in doc.get("steps", []) if s.get("op") != "export"]
    for s in steps:
        if s.get("op") in ("select_shape", "exchange") and "shape" in s: s["shape"] = chair
    if steps and steps[0].get("op") != "select_shape":
        steps.insert(0, {"op": "select_shape", "shape": chair})
    if steps:
        name = "steps_" + os.path.basename(path)[:-5] + ".http"
        open(os.path.join(out, name), "wb").write(
            req("POST", "/api/sessions/SESSION/steps", json.dumps({"steps": steps})))
PY
echo "seeds in $out: $(find "$out" -type f | wc -l) files"
