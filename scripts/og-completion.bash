# bash completion for og (installed as PREFIX/share/bash-completion/completions/og)
_og() {
  local cur prev words cword
  _init_completion || return
  local commands="list new render frame run gallery config"
  if ((cword == 1)); then
    COMPREPLY=($(compgen -W "$commands --help" -- "$cur"))
    return
  fi
  local render_options="--frames --frame --size --format --out --seed --keys --fps --renderer --watch"
  case $prev in
    --format) COMPREPLY=($(compgen -W "png svg pdf eps mp4 gif" -- "$cur")); return ;;
    --renderer) COMPREPLY=($(compgen -W "auto gl cpu" -- "$cur")); return ;;
    --out) _filedir; return ;;
    --size) COMPREPLY=($(compgen -W "1280x720 1920x1080 800x600" -- "$cur")); return ;;
    --frames | --frame | --seed | --keys | --fps | --loop-frames) return ;;
    --scenes)  # names, comma-separated: complete the last
      local done="" last=$cur
      [[ $cur == *,* ]] && done=${cur%,*}, last=${cur##*,}
      COMPREPLY=($(compgen -P "$done" -W "$("${words[0]}" list 2>/dev/null)" -- "$last"))
      return ;;
  esac
  local command=${words[1]} options=""
  case $command in
    list) options="--long" ;;
    new) options="--2d --3d --koch --lsystem --out" ;;
    render) options="$render_options" ;;
    run) options="--render $render_options" ;;
    frame) options="--frame --json --keys --size" ;;
    gallery) options="--out --size --scenes --loop-frames --window" ;;
  esac
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$options --help" -- "$cur"))
  elif [[ $command == render || $command == run || $command == frame ]] && ((cword == 2)); then
    # a gallery scene or a .cpp file
    COMPREPLY=($(compgen -W "$("${words[0]}" list 2>/dev/null)" -- "$cur"))
    _filedir cpp
  fi
}
complete -F _og og
