# Helpers shared by the install and package tests (sourced, not run).
# Every check prints what it checked; the first failure exits 1 with the reason.
set -euo pipefail

fail() { echo "FAIL: $*" >&2; exit 1; }
ok() { echo "ok: $*"; }

# png_size FILE -> "W H", read from the IHDR chunk (bytes 16..23, big-endian).
png_size() {
  local sig
  sig=$(od -An -tx1 -N8 "$1" | tr -d ' \n')
  [[ $sig == 89504e470d0a1a0a ]] || fail "$1 is not a PNG file"
  local w h
  w=$(od -An -tu1 -j16 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  h=$(od -An -tu1 -j20 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  echo "$w $h"
}

# expect_file PATH: PATH exists and is a non-empty regular file.
expect_file() { [[ -f $1 && -s $1 ]] || fail "missing or empty: $1"; }

# run_cli_checks BIN_DIR DATA_DIR VERSION SOURCE_DIR: graspbox-cli from BIN_DIR, run from an
# unrelated folder with GRASPBOX_DATA_DIR unset, must find its resources in DATA_DIR by itself.
run_cli_checks() {
  local bin=$1 data=$2 version=$3 source=$4
  local work
  work=$(mktemp -d)
  trap 'rm -rf "$work"' RETURN
  cd "$work"
  unset GRASPBOX_DATA_DIR

  local out rc
  out=$("$bin/graspbox-cli" --version)
  [[ $out == "graspbox-cli $version" ]] || fail "graspbox-cli --version printed '$out', want 'graspbox-cli $version'"
  ok "graspbox-cli --version: $out"

  "$bin/graspbox-cli" info --json >info.json || fail "graspbox-cli info --json exited $?"
  grep -Fq "\"file\": \"$data/robots/graspbox_arm_hand/arm_hand.urdf\"" info.json \
    || { cat info.json; fail "info --json: robot file is not $data/robots/graspbox_arm_hand/arm_hand.urdf"; }
  grep -Fq "\"hand_file\": \"$data/robots/graspbox_arm_hand/hand.yaml\"" info.json \
    || fail "info --json: hand file is not under $data"
  grep -Fq "\"scene_file\": \"$data/scenes/default.scene.yaml\"" info.json \
    || fail "info --json: scene file is not under $data"
  # Every absolute path it names is inside the installed tree (none in the source or build tree).
  local p
  while read -r p; do
    [[ $p == "$data"/* ]] || fail "info --json names $p, outside $data (source tree: $source)"
  done < <(grep -o '"/[^"]*"' info.json | tr -d '"')
  grep -q '"dof": 24' info.json || fail "info --json: the built-in robot should have 24 dof"
  ok "graspbox-cli info --json: robot, hand and scene files under $data"

  "$bin/graspbox-cli" info >info.txt || fail "graspbox-cli info exited $?"
  grep -q "^robot: " info.txt || fail "graspbox-cli info: no 'robot:' line"
  ok "graspbox-cli info"

  rc=0
  "$bin/graspbox-cli" plan --samples 5 --seed 1 >plan.txt 2>plan.err || rc=$?
  [[ $rc == 0 || $rc == 3 ]] || { cat plan.err; fail "graspbox-cli plan --samples 5 exited $rc (0 or 3 expected)"; }
  ok "graspbox-cli plan --samples 5: exit $rc ($([[ $rc == 0 ]] && echo 'grasp found' || echo 'ran, no grasp'))"

  # The lookup is really relative to the executable: a lone copy elsewhere finds nothing...
  mkdir lone
  cp "$bin/graspbox-cli" lone/
  rc=0
  lone/graspbox-cli info >/dev/null 2>lone.err || rc=$?
  [[ $rc == 1 ]] || fail "a copy of graspbox-cli without share/graspbox beside it exited $rc, want 1"
  grep -q "GRASPBOX_DATA_DIR" lone.err || fail "its error does not say how to point it at the resources"
  ok "a lone copy of graspbox-cli fails with: $(head -1 lone.err)"
  # ...and GRASPBOX_DATA_DIR, when set, wins over the installed tree.
  rc=0
  GRASPBOX_DATA_DIR="$work/lone" "$bin/graspbox-cli" info >/dev/null 2>&1 || rc=$?
  [[ $rc == 1 ]] || fail "GRASPBOX_DATA_DIR pointing to an empty folder: exit $rc, want 1"
  ok "GRASPBOX_DATA_DIR overrides the installed resources"
  cd /
}
