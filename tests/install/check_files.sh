#!/usr/bin/env bash
# The installed tree holds the desktop entries, icons, AppStream metadata, file types, man pages and
# completion where desktops and tools look for them, and the validators accept them.
# usage: check_files.sh PREFIX VERSION WITH_GUI(ON|OFF)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
prefix=$1 version=$2 gui=$3
share=$prefix/share
id=io.github.graspbox.Graspbox

expect_file "$share/mime/packages/graspbox.xml"
expect_file "$share/man/man1/graspbox-cli.1"
expect_file "$share/bash-completion/completions/graspbox-cli"
ok "file types, graspbox-cli man page and bash completion installed"

if [[ $gui == ON ]]; then
  for f in $id $id.OpenScene $id.OpenObject; do expect_file "$share/applications/$f.desktop"; done
  grep -qx "Exec=graspbox" "$share/applications/$id.desktop" || fail "$id.desktop does not start graspbox"
  grep -qx "Icon=$id" "$share/applications/$id.desktop" || fail "$id.desktop does not name the icon $id"
  grep -qx "MimeType=application/x-graspbox-scene;" "$share/applications/$id.OpenScene.desktop" \
    || fail "the scene handler does not claim application/x-graspbox-scene"
  ok "desktop entries in share/applications"
  for size in 16 32 48 64 128 256; do
    png=$share/icons/hicolor/${size}x${size}/apps/$id.png
    expect_file "$png"
    [[ $(png_size "$png") == "$size $size" ]] || fail "$png is $(png_size "$png"), want $size x $size"
  done
  expect_file "$share/icons/hicolor/scalable/apps/$id.svg"
  ok "icon at 16..256 px (sizes read from the PNG headers) and scalable"
  meta=$share/metainfo/$id.metainfo.xml
  expect_file "$meta"
  grep -q "<release version=\"$version\"" "$meta" || fail "metainfo release is not $version"
  grep -q "<launchable type=\"desktop-id\">$id.desktop</launchable>" "$meta" || fail "metainfo launchable"
  ok "AppStream metadata in share/metainfo, release $version"
  expect_file "$share/man/man1/graspbox.1"
  ok "graspbox man page"
fi

grep -q "^\.TH GRASPBOX\\\\-CLI 1 .*\"Graspbox $version\"" "$share/man/man1/graspbox-cli.1" \
  || fail "graspbox-cli.1 does not carry version $version"
ok "man page version $version"

# The completion offers exactly the commands `graspbox-cli --help` lists, and for each command the
# options its --help lists.
completions() { # words typed so far -> the completions of an empty next word
  bash -c 'source "$1"; shift; COMP_WORDS=("$@" ""); COMP_CWORD=$#; _graspbox_cli; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$share/bash-completion/completions/graspbox-cli" graspbox-cli "$@" | sort -u
}
# The options --help lists: the first word of its option lines (not options named in descriptions).
help_options() { "$prefix/bin/graspbox-cli" "$@" --help | sed -n 's/^ *\(-[a-zA-Z], *\)\{0,1\}\(--[a-z][a-z-]*\).*/\2/p' | sort -u; }
commands=$("$prefix/bin/graspbox-cli" --help | sed -n '/^Subcommands:/,$p' | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p' | sort -u)
[[ -n $commands ]] || fail "graspbox-cli --help lists no commands"
[[ $(completions | grep -v -- '^-') == "$commands" ]] \
  || fail "completion offers the commands [$(completions | grep -v -- '^-' | tr '\n' ' ')], --help lists [$(echo $commands)]"
for c in $commands; do
  want=$(help_options "$c")
  got=$(completions "$c" | grep -- '^--')
  [[ $got == "$want" ]] || fail "completion of '$c' offers [$(echo $got)], its --help lists [$(echo $want)]"
done
[[ $(completions plan --final-test | tr '\n' ' ') == "combination fast hull " ]] || fail "completion of --final-test"
ok "bash completion matches --help: commands $(echo $commands), and each one's options"

# The man page describes every command.
section=$(sed -n '/^\.SH COMMANDS/,/^\.SH OPTIONS/p' "$share/man/man1/graspbox-cli.1")
for c in $commands; do
  grep -q "^\.B $c\$" <<<"$section" || fail "graspbox-cli.1 does not describe the command '$c' under COMMANDS"
done
ok "graspbox-cli.1 describes every command"

# Every option a --help lists is in the man page (troff spells "--a-b" as "\-\-a\-b").
man_has_options() { # MAN_PAGE HELP_TEXT
  local o
  for o in $(grep -o -- '--[a-z][a-z-]*' <<<"$2" | sort -u); do
    grep -qF -- "${o//-/\\-}" "$1" || fail "$(basename "$1") does not mention $o"
  done
}
for c in "" $commands; do
  man_has_options "$share/man/man1/graspbox-cli.1" "$("$prefix/bin/graspbox-cli" $c --help)"
done
if [[ $gui == ON ]]; then
  man_has_options "$share/man/man1/graspbox.1" "$("$prefix/bin/graspbox" --help)"
  if "$prefix/bin/graspbox" --help | grep -q -- --headless; then
    man_has_options "$share/man/man1/graspbox.1" "$("$prefix/bin/graspbox" --headless --help)"
  fi
fi
ok "the man pages mention every option of the --help texts"

# Validators: each runs where its tool is installed (Debian: desktop-file-utils, appstream, groff-base,
# shared-mime-info, libglib2.0-bin); a missing tool is reported, not hidden.
missing=()
if [[ $gui == ON ]]; then
  if command -v desktop-file-validate >/dev/null; then
    for f in "$share"/applications/*.desktop; do
      out=$(desktop-file-validate "$f" 2>&1) || fail "desktop-file-validate $f: $out"
      [[ -z $out ]] || fail "desktop-file-validate $f: $out"
    done
    ok "desktop-file-validate: no errors, warnings or hints"
  else missing+=(desktop-file-validate); fi
  if command -v appstreamcli >/dev/null; then
    out=$(appstreamcli validate --no-net "$share/metainfo/$id.metainfo.xml" 2>&1) || fail "appstreamcli validate: $out"
    ok "appstreamcli validate --no-net: $(echo "$out" | tail -1)"
  else missing+=(appstreamcli); fi
fi
if command -v groff >/dev/null; then
  for m in "$share"/man/man1/*.1; do
    out=$(groff -man -ww -z -Tutf8 "$m" 2>&1) || fail "groff $m: $out"
    [[ -z $out ]] || fail "groff warns about $m: $out"
  done
  ok "man pages format without groff warnings"
else missing+=(groff); fi
if command -v update-mime-database >/dev/null && command -v gio >/dev/null \
   && [[ -f /usr/share/mime/packages/freedesktop.org.xml ]]; then
  db=$(mktemp -d)
  trap 'rm -rf "$db"' EXIT
  mkdir -p "$db/share/mime/packages" "$db/home"
  cp /usr/share/mime/packages/freedesktop.org.xml "$share/mime/packages/graspbox.xml" "$db/share/mime/packages/"
  PKGSYSTEM_ENABLE_FSYNC=0 update-mime-database "$db/share/mime" >/dev/null || fail "update-mime-database rejects graspbox.xml"
  type_of() { XDG_DATA_DIRS=$db/share XDG_DATA_HOME=$db/home gio info -a standard::content-type "$1" | sed -n 's/.*content-type: //p'; }
  data=$share/graspbox
  declare -A want=(
    [scenes/default.scene.yaml]=application/x-graspbox-scene
    [objects/vase.object.yaml]=application/x-graspbox-object
    [robots/graspbox_arm_hand/hand.yaml]=application/x-graspbox-hand
    [robots/graspbox_arm_hand/arm_hand.urdf]=model/x-urdf
    [$db/other.yaml]=application/x-yaml)
  printf 'graspbox_scenario: 1\nname: other\n' >"$db/other.yaml"   # not a scene, object or hand
  for f in "${!want[@]}"; do
    [[ $f == /* ]] && path=$f || path=$data/$f
    got=$(type_of "$path")
    [[ $got == "${want[$f]}" ]] || fail "$f has type '$got', want ${want[$f]}"
  done
  # A hand file under a name that says nothing is recognised by its content.
  cp "$data/robots/graspbox_arm_hand/hand.yaml" "$db/unnamed"
  [[ $(type_of "$db/unnamed") == application/x-graspbox-hand ]] || fail "hand file not recognised by content"
  ok "shared-mime-info types scene, object, hand and URDF files (by name, and a hand file by content)"
else missing+=(update-mime-database/gio); fi

if ((${#missing[@]})); then
  echo "not validated (tool not installed): ${missing[*]}"
  exit 77
fi
