# bash completion of graspbox-cli (installed as share/bash-completion/completions/graspbox-cli).
# Written by hand from the commands' --help; keep it in step with app/cli/Commands.cpp.
_graspbox_cli()
{
  local cur prev cmd i
  COMPREPLY=()
  cur=${COMP_WORDS[COMP_CWORD]}
  prev=${COMP_WORDS[COMP_CWORD-1]}
  cmd=
  for ((i = 1; i < COMP_CWORD; i++)); do
    case ${COMP_WORDS[i]} in
      info | plan | path | closure | batch | export) cmd=${COMP_WORDS[i]}; break ;;
      hand) cmd=hand ;;
      init | suggest-grc) [[ $cmd == hand ]] && { cmd=hand-${COMP_WORDS[i]}; break; } ;;
    esac
  done
  if [[ $cmd == hand-init && $prev == --styles ]]; then
    COMPREPLY=($(compgen -W "power pinch tripod power,pinch,tripod" -- "$cur")); return
  fi

  case $prev in
    --scene) COMPREPLY=($(compgen -f -X '!*.scene.yaml' -- "$cur") $(compgen -d -- "$cur")); return ;;
    --robot | --arm) COMPREPLY=($(compgen -f -X '!*.urdf' -- "$cur") $(compgen -d -- "$cur")); return ;;
    --hand | --out) [[ $cmd == batch || $cmd == export ]] && { COMPREPLY=($(compgen -f -- "$cur")); return; }
      COMPREPLY=($(compgen -f -X '!*.yaml' -- "$cur") $(compgen -d -- "$cur")); return ;;
    --contacts | --grasp | --plan) COMPREPLY=($(compgen -f -X '!*.json' -- "$cur") $(compgen -d -- "$cur")); return ;;
    --start) COMPREPLY=($(compgen -f -X '!*.scene.yaml' -- "$cur") $(compgen -d -- "$cur")); return ;;
    --object | --objects | --batch | --trace | --trajectory) COMPREPLY=($(compgen -f -- "$cur")); return ;;
    --package-path) COMPREPLY=($(compgen -d -- "$cur")); return ;;
    --final-test) COMPREPLY=($(compgen -W "fast hull combination" -- "$cur")); return ;;
    --prefilter) COMPREPLY=($(compgen -W "none ellipsoid" -- "$cur")); return ;;
    --styles) COMPREPLY=($(compgen -W "in-turn best" -- "$cur")); return ;;
    --palm-candidates) COMPREPLY=($(compgen -W "extended paper" -- "$cur")); return ;;
    --palm-ranking) COMPREPLY=($(compgen -W "wrist-norm score" -- "$cur")); return ;;
    --contact-model) COMPREPLY=($(compgen -W "point soft_finger" -- "$cur")); return ;;
    --format) COMPREPLY=($(compgen -W "moveit" -- "$cur")); return ;;
    --frame) COMPREPLY=($(compgen -W "world object" -- "$cur")); return ;;
    --ros) COMPREPLY=($(compgen -W "1 2" -- "$cur")); return ;;
    --planner) COMPREPLY=($(compgen -W "prm lazyprm rrtconnect" -- "$cur")); return ;;
    --mass | --scale | --style | --palm | --seed | --seeds | --threads | --simplify-time | --grasp-tries | --world-frame | --object-frame | --retreat | --count | --samples | --time | --object-pose | --object-rest | --torsional-friction | --mount | --mount-xyz | --mount-rpy | --base-xyz | --base-rpy | --mu | --f-max | --k | --alpha | --delta-f) return ;;
  esac

  local model="--scene --robot --hand --arm --mount --mount-xyz --mount-rpy --base-xyz --base-rpy --object --mass --scale --object-pose --object-rest --package-path"
  local words
  case $cmd in
    info) words="$model --json --help" ;;
    plan) words="$model --style --seed --count --samples --time --styles --palm-candidates --palm-ranking --approach-from-base --final-test --prefilter --contact-model --torsional-friction --mu --f-max --k --alpha --delta-f --trace --json --help" ;;
    path) words="$model --grasp --start --planner --time --simplify-time --grasp-tries --seed --style --styles --palm-candidates --palm-ranking --approach-from-base --final-test --prefilter --contact-model --torsional-friction --mu --f-max --k --alpha --delta-f --trajectory --json --help" ;;
    closure) words="--contacts --final-test --json --help" ;;
    batch) words="${model/--object /--objects } --seeds --out --threads --style --count --samples --time --timing --styles --palm-candidates --palm-ranking --approach-from-base --final-test --prefilter --contact-model --torsional-friction --mu --f-max --k --alpha --delta-f --help" ;;
    export) words="--scene --robot --hand --arm --mount --mount-xyz --mount-rpy --base-xyz --base-rpy --package-path --plan --batch --format --frame --world-frame --object-frame --retreat --ros --out --help" ;;
    hand) words="init suggest-grc --help" ;;
    hand-init) words="--robot --arm --mount --mount-xyz --mount-rpy --palm --out --styles --help" ;;
    hand-suggest-grc) words="$model --style --help" ;;
    *) words="info plan path closure batch export hand --verbose --version --help" ;;
  esac
  COMPREPLY=($(compgen -W "$words" -- "$cur"))
}
complete -o filenames -F _graspbox_cli graspbox-cli
