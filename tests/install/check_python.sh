#!/usr/bin/env bash
# The installed Python module imports from an unrelated folder with Debian's python3, finds the
# installed resources by itself and plans on the built-in scene.
# usage: check_python.sh PREFIX PYTHON
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
prefix=$(realpath "$1") python=$2
site=$prefix/lib/python3/dist-packages
expect_file "$site/graspbox/__init__.py"
expect_file "$site/graspbox/batch.py"
ls "$site"/graspbox/_graspbox*.so >/dev/null 2>&1 || fail "no $site/graspbox/_graspbox*.so"
cd "$(mktemp -d)"
out=$(env -u GRASPBOX_DATA_DIR PYTHONPATH="$site" "$python" -c '
import os, graspbox
plan = graspbox.plan(seed=1, samples=20)
print(os.environ["GRASPBOX_DATA_DIR"], graspbox.__file__, plan["status"])
') || fail "the installed module does not plan"
read -r data file status <<<"$out"
[[ $data == "$prefix/share/graspbox" ]] || fail "the module found resources in $data, want $prefix/share/graspbox"
[[ $file == "$site/graspbox/__init__.py" ]] || fail "imported $file, not the installed module"
ok "installed module graspbox plans (status $status) with the resources of $data"
