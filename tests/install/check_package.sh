#!/usr/bin/env bash
# Builds the Debian package with CPack, checks its control fields (Depends computed by
# dpkg-shlibdeps) and contents, unpacks it into a throw-away root and runs graspbox-cli from there.
# usage: check_package.sh BUILD_DIR OUT_DIR VERSION SOURCE_DIR WITH_GUI(ON|OFF)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
build=$1 out=$2 version=$3 source=$4 gui=$5
command -v dpkg-shlibdeps >/dev/null || { echo "dpkg-shlibdeps missing (Debian package dpkg-dev)"; exit 77; }
rm -rf "$out"
mkdir -p "$out"
start=$(date +%s)
"${CPACK:-cpack}" --config "$build/CPackConfig.cmake" -G DEB -B "$out" >"$out/cpack.log" 2>&1 \
  || { cat "$out/cpack.log"; fail "cpack -G DEB failed"; }
arch=$(dpkg --print-architecture)
deb=$out/graspbox_${version}_${arch}.deb
expect_file "$deb"
ok "cpack -G DEB: $(basename "$deb"), $(( $(stat -c %s "$deb") / 1024 )) KiB, $(( $(date +%s) - start )) s"

field() { dpkg-deb -f "$deb" "$1"; }
[[ $(field Package) == graspbox ]] || fail "Package: $(field Package)"
[[ $(field Version) == "$version" ]] || fail "Version: $(field Version), want $version"
[[ $(field Architecture) == "$arch" ]] || fail "Architecture: $(field Architecture)"
[[ $(field Section) == science ]] || fail "Section: $(field Section)"
[[ $(field Maintainer) == *"<"*"@"*">" ]] || fail "Maintainer is not 'Name <email>': $(field Maintainer)"
[[ -n $(field Description) ]] || fail "no Description"
depends=$(field Depends)
# graspbox-cli's info and plan load meshes (assimp), scene and hand files (yaml-cpp) and URDF
# (urdfdom), check collisions (FCL) and build hulls (qhull), all from shared libraries: their
# packages must appear, with versions from the libraries' shlibs/symbols files.
for lib in libc6 libstdc++6 libassimp libyaml-cpp liburdfdom-model libfcl libqhull-r; do
  [[ $depends == *"$lib"* ]] || fail "Depends lacks $lib: $depends"
done
if [[ $gui == ON ]]; then
  for lib in libqt5widgets5 libvtk9; do
    [[ $depends == *"$lib"* ]] || fail "Depends lacks $lib (graspbox): $depends"
  done
fi
[[ $depends == *"(>="* ]] || fail "Depends has no versions: not from dpkg-shlibdeps? $depends"
ok "control: graspbox $version $arch, section science, Depends from dpkg-shlibdeps: $depends"

dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' >"$out/contents.txt"
want=(/usr/bin/graspbox-cli /usr/share/graspbox/robots/graspbox_arm_hand/arm_hand.urdf
  /usr/share/graspbox/scenes/default.scene.yaml /usr/share/mime/packages/graspbox.xml
  /usr/share/man/man1/graspbox-cli.1)
if [[ $gui == ON ]]; then
  want+=(/usr/bin/graspbox /usr/share/applications/io.github.graspbox.Graspbox.desktop
    /usr/share/metainfo/io.github.graspbox.Graspbox.metainfo.xml
    /usr/share/icons/hicolor/48x48/apps/io.github.graspbox.Graspbox.png /usr/share/man/man1/graspbox.1)
fi
for f in "${want[@]}"; do grep -qx "$f" "$out/contents.txt" || fail "package lacks $f"; done
ok "package holds the programs, resources, desktop files, icons, metainfo and man pages"

root=$out/root
dpkg -x "$deb" "$root"
root=$(realpath "$root")
run_cli_checks "$root/usr/bin" "$root/usr/share/graspbox" "$version" "$source"
if [[ $gui == ON ]]; then
  v=$(cd / && env -u GRASPBOX_DATA_DIR "$root/usr/bin/graspbox" --version)
  [[ $v == "graspbox $version" ]] || fail "unpacked graspbox --version: $v"
  ok "unpacked graspbox --version: $v"
fi
rm -rf "$root"

# The .tar.gz holds the same tree under graspbox-<version>-<system>/ and runs where it is unpacked.
"${CPACK:-cpack}" --config "$build/CPackConfig.cmake" -G TGZ -B "$out" >"$out/cpack-tgz.log" 2>&1 \
  || { cat "$out/cpack-tgz.log"; fail "cpack -G TGZ failed"; }
tgz=$(ls "$out"/graspbox-"$version"-*.tar.gz)
mkdir "$out/tgz"
tar -xzf "$tgz" -C "$out/tgz"
top=$(realpath "$out"/tgz/graspbox-"$version"-*)
ok "cpack -G TGZ: $(basename "$tgz")"
run_cli_checks "$top/bin" "$top/share/graspbox" "$version" "$source"
rm -rf "$out/tgz" "$out/_CPack_Packages"
echo "package test: $(( $(date +%s) - start )) s"
