#!/bin/sh
# Times how graspbox-cli refuses hostile input files (docs/PERFORMANCE.md, "Hostile files").
# Generates the fixtures in a temporary folder, runs each through `graspbox-cli info` (or `closure`)
# once and prints: wall and CPU seconds, peak resident memory, exit code and the error line.
# Usage: tools/hostile-timing.sh [path/to/graspbox-cli]   (default: build/bin/graspbox-cli)
set -eu
cli=${1:-build/bin/graspbox-cli}
[ -x "$cli" ] || { echo "no $cli: build it first (ninja -C build graspbox-cli)" >&2; exit 2; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

python3 - "$dir" <<'EOF'
import base64, json, os, struct, sys
d = sys.argv[1]
def w(name, data):
    with open(os.path.join(d, name), 'wb') as f:
        f.write(data.encode() if isinstance(data, str) else data)
w('count.stl', b' ' * 80 + struct.pack('<I', 4000000000) + b'\0' * 216)
w('count.ply', 'ply\nformat ascii 1.0\nelement vertex 350000000000\nproperty float x\n'
  'property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n'
  'end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n')
w('count.off', 'OFF\n350000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n')
head = '<?xml version="1.0"?><COLLADA version="1.4.1">'
w('count.dae', head + '<library_geometries><geometry id="g"><mesh><source id="p">'
  '<float_array id="pa" count="3500000000">0 0 0 1 0 0 0 1 0</float_array></source>'
  '</mesh></geometry></library_geometries></COLLADA>')
w('nested.dae', head + '<library_visual_scenes><visual_scene id="s">' + '<node>' * 100000 +
  '</node>' * 100000 + '</visual_scene></library_visual_scenes></COLLADA>')
buf = base64.b64encode(struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)).decode()
g = {"asset": {"version": "2.0"},
     "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64," + buf}],
     "bufferViews": [{"buffer": 0, "byteLength": 36}],
     "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3000000000, "type": "VEC3"}],
     "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
     "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
w('accessor.gltf', json.dumps(g))
w('many.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' + 'f 1 2 3\n' * 5000001)
w('vertices.obj', 'v 0 0 0\n' * 15000001)
w('deep.urdf', '<robot name="r"><link name="a">' + '<x>' * 200000 + '</x>' * 200000 +
  '</link></robot>')
w('cycle.urdf', '<robot name="r"><link name="a"/><link name="b"/><joint name="j1" type="fixed">'
  '<parent link="a"/><child link="b"/></joint><joint name="j2" type="fixed"><parent link="b"/>'
  '<child link="a"/></joint></robot>')
w('mesh.urdf', '<robot name="r"><link name="a"><visual><geometry><mesh filename="count.stl"/>'
  '</geometry></visual></link></robot>')
w('deep.hand.yaml', 'graspbox_hand: 1\nfingers: ' + '[' * 100000 + ']' * 100000 + '\n')
bomb = 'l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n' + ''.join(
    'l%d: &l%d [%s]\n' % (k, k, ', '.join(['*l%d' % (k - 1)] * 10)) for k in range(1, 8))
w('bomb.hand.yaml', 'graspbox_hand: 1\n' + bomb)
w('deep.scene.yaml', 'graspbox_scene: 1\nrobot: ' + '[' * 100000 + ']' * 100000 + '\n')
w('deep.object.yaml', 'graspbox_object: 1\nmesh: ' + '{a: ' * 100000 + 'x' + '}' * 100000 + '\n')
w('deep.json', '{"contacts": ' + '[' * 1000000 + ']' * 1000000 + '}')
w('values.json', '{"contacts": [' + '0,' * 3000000 + '0]}')
EOF
truncate -s 300M "$dir/big.obj"

run() {
  label=$1
  shift
  start=$(date +%s.%N)
  set +e
  /usr/bin/time -f '%U %S %M' -o "$dir/mem" "$cli" "$@" >/dev/null 2>"$dir/err"
  code=$?
  set -e
  end=$(date +%s.%N)
  set -- $(tail -n 1 "$dir/mem")
  printf '| %s | %.2f s | %.2f s | %s MB | %s | %s |\n' "$label" "$(echo "$end - $start" | bc)" \
    "$(echo "$1 + $2" | bc)" "$(($3 / 1024))" "$code" \
    "$(head -c 150 "$dir/err" | sed "s|$dir/||g; s|graspbox-cli: error: ||")"
}

echo "| fixture | wall time | CPU time | peak RSS | exit | error |"
echo "|---|---|---|---|---|---|"
for f in count.stl count.ply count.off count.dae nested.dae accessor.gltf many.obj vertices.obj big.obj; do
  run "mesh $f" info --object "$dir/$f" --mass 1
done
for f in deep.urdf cycle.urdf mesh.urdf; do run "URDF $f" info --robot "$dir/$f"; done
for f in deep.hand.yaml bomb.hand.yaml; do run "hand $f" info --hand "$dir/$f"; done
run "scene deep.scene.yaml" info --scene "$dir/deep.scene.yaml"
run "sidecar deep.object.yaml" info --object "$dir/deep.object.yaml"
for f in deep.json values.json; do run "contacts $f" closure --contacts "$dir/$f"; done
