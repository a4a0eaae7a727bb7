#!/usr/bin/env bash
# Fixture: installs the build tree into a fresh prefix with `cmake --install`, then moves the prefix
# (an installed tree must not depend on where it was installed).
# usage: install_tree.sh BUILD_DIR PREFIX
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
build=$1 prefix=$2
rm -rf "$prefix" "$prefix.staged"
"${CMAKE:-cmake}" --install "$build" --prefix "$prefix.staged" >"$prefix.install.log" || { cat "$prefix.install.log"; fail "cmake --install failed"; }
mv "$prefix.staged" "$prefix"
ok "installed $(grep -c '^-- Installing' "$prefix.install.log") files into a prefix, then moved it to $prefix"
