#!/usr/bin/env bash
# The installed graspbox-cli runs from an unrelated folder and finds the installed resources.
# usage: check_cli.sh PREFIX VERSION SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
prefix=$(realpath "$1") version=$2 source=$3
[[ -x $prefix/bin/graspbox-cli ]] || fail "no $prefix/bin/graspbox-cli"
for d in robots objects scenes scenarios; do
  [[ -d $prefix/share/graspbox/$d ]] || fail "no $prefix/share/graspbox/$d"
done
expect_file "$prefix/share/graspbox/robots/graspbox_arm_hand/arm_hand.urdf"
expect_file "$prefix/share/graspbox/objects/vase.stl"
ok "resources in $prefix/share/graspbox"
run_cli_checks "$prefix/bin" "$prefix/share/graspbox" "$version" "$source"
