#!/usr/bin/env bash
# Another CMake project builds against the installed tree with find_package(Graspbox CONFIG) and
# #include <graspbox/graspbox.h>, runs, and plans what the installed graspbox-cli plans.
# usage: check_consumer.sh PREFIX SOURCE_DIR VERSION
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
prefix=$(realpath "$1") source=$2 version=$3
expect_file "$prefix/include/graspbox/graspbox.h"
[[ ! -e $prefix/include/graspbox/io/XmlBounds.h ]] || fail "an implementation header is installed"
grep -q '#include "' "$prefix/include/graspbox/planner/GraspPlanner.h" \
  && fail "installed headers still include by quotes"
config=$(find "$prefix" -name GraspboxConfig.cmake | head -1)
[[ -n $config ]] || fail "no GraspboxConfig.cmake under $prefix"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"${CMAKE:-cmake}" -S "$source/tests/install/consumer" -B "$work" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$work.log" 2>&1 || { cat "$work.log"; fail "the consumer does not configure"; }
ninja -C "$work" >>"$work.log" 2>&1 || { tail -30 "$work.log"; fail "the consumer does not build"; }
got=$(GRASPBOX_DATA_DIR=$prefix/share/graspbox "$work/consumer") || fail "the consumer failed"
want=$(GRASPBOX_DATA_DIR=$prefix/share/graspbox "$prefix/bin/graspbox-cli" plan --json --seed 1 --samples 40 --time 900000 \
  | python3 -c 'import json,sys; d=json.load(sys.stdin); g=d["grasps"][0]; print("found 1 style %d epsilon %.17g" % (g["style"], g["epsilon"]))')
[[ $got == "$want version $version" ]] || fail "the consumer says '$got', graspbox-cli '$want'"
ok "a CMake project found Graspbox $version (graspbox::core), built with <graspbox/graspbox.h> and planned as graspbox-cli: $want"
