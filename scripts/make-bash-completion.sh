#!/usr/bin/env bash
# Writes pbound's bash completion script to stdout, generated from `PBOUND --help-all`, so that
# it completes exactly the subcommands and options the binary has.
# usage: scripts/make-bash-completion.sh path/to/pbound > pbound.bash
set -euo pipefail
help=$("$1" --help-all)

# "pbound NAME:" starts a subcommand's part; an option line is "  [-x,]--name [TYPE] ...": it
# takes a value when a TYPE (TEXT, FLOAT, INT, UINT...) follows the name.
parsed=$(awk '
  /^pbound [a-z]+:$/ { cmd = substr($2, 1, length($2) - 1); next }
  /^Subcommands:$/ { cmd = "-"; next }
  /^  -/ {
    n = split($1, names, ",")
    valued = ($2 ~ /^[A-Z][A-Z0-9_]*(:.*)?$/)
    key = (cmd == "" ? "_" : cmd)
    for (i = 1; i <= n; i++) {
      opts[key] = opts[key] " " names[i]
      if (valued) vals[key] = vals[key] " " names[i]
    }
    next
  }
  cmd == "-" && /^  [a-z]+ / { commands = commands " " $1 }
  END {
    print "commands=\"" substr(commands, 2) "\""
    for (k in opts) print k "\t" substr(opts[k], 2) "\t" substr(vals[k], 2)
  }' <<<"$help" | sort)

commands=$(sed -n 's/^commands="\(.*\)"$/\1/p' <<<"$parsed")
cases=""
global_opts="" global_vals=""
while IFS=$'\t' read -r key opts vals; do
  [[ "$key" == commands=* ]] && continue
  if [[ "$key" == "_" ]]; then
    global_opts=$opts global_vals=$vals
  else
    cases+="    $key) opts=\"-h --help $opts\"; valued=\"$vals\" ;;"$'\n'  # -h is in every subcommand
  fi
done <<<"$parsed"

cat <<SCRIPT
# bash completion for pbound, generated from \`pbound --help-all\` by scripts/make-bash-completion.sh
_pbound() {
  local cur=\${COMP_WORDS[COMP_CWORD]} prev=\${COMP_WORDS[COMP_CWORD-1]}
  local commands="$commands"
  local cmd="" i opts valued
  for ((i = 1; i < COMP_CWORD; i++)); do
    case " \$commands " in *" \${COMP_WORDS[i]} "*) cmd=\${COMP_WORDS[i]}; break ;; esac
  done
  case "\$cmd" in
$cases    *) opts="$global_opts"; valued="$global_vals" ;;
  esac
  case " \$valued " in
    *" \$prev "*) COMPREPLY=(\$(compgen -f -- "\$cur")); return 0 ;;  # an option's value: files by default
  esac
  if [[ \$cur == -* ]]; then
    COMPREPLY=(\$(compgen -W "\$opts" -- "\$cur"))
  elif [[ -z \$cmd ]]; then
    COMPREPLY=(\$(compgen -W "\$commands" -- "\$cur"))
  else
    COMPREPLY=(\$(compgen -f -- "\$cur"))  # spec files, proof logs
  fi
  return 0
}
complete -o filenames -o bashdefault -F _pbound pbound
SCRIPT
