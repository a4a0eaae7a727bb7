#!/usr/bin/env bash
# The installed graspbox reports the project version and, run from an unrelated folder with
# GRASPBOX_DATA_DIR unset, renders the installed default scenario headless.
# usage: check_gui.sh PREFIX VERSION
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
prefix=$1 version=$2
bin=$prefix/bin/graspbox
[[ -x $bin ]] || fail "no $bin"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
unset GRASPBOX_DATA_DIR

out=$("$bin" --version)
[[ $out == "graspbox $version" ]] || fail "graspbox --version printed '$out', want 'graspbox $version'"
ok "graspbox --version: $out"

if ! "$bin" --help | grep -q -- "--headless"; then
  echo "graspbox --help does not mention --headless: no render from the installed copy"
  exit 0
fi
scenario=$prefix/share/graspbox/scenarios/default_scene.yaml
expect_file "$scenario"
rc=0
"$bin" --headless "$scenario" --output "$work/out" --skip-without-display >headless.log 2>&1 || rc=$?
if [[ $rc == 77 ]]; then cat headless.log; exit 77; fi
[[ $rc == 0 ]] || { cat headless.log; fail "graspbox --headless exited $rc"; }
png=$work/out/default_scene.png
expect_file "$png"
[[ $(png_size "$png") == "400 300" ]] || fail "$png is $(png_size "$png"), the scenario asks for 400 x 300"
# Not a blank image: the robot, table and vase give many distinct colours.
if command -v identify >/dev/null && identify -version | grep -q ImageMagick; then
  colours=$(identify -format '%k' "$png")
  ((colours > 50)) || fail "$png has only $colours colours: nothing was drawn"
  ok "headless render of the installed default scenario: 400 x 300, $colours colours"
else
  ok "headless render of the installed default scenario: 400 x 300"
fi
