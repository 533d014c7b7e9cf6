#!/usr/bin/env bash
# The seams run one way: cli/ -> render/ -> src/ and cli/ -> plugins/ -> src/. src/ (the host)
# includes neither a plugin, the rendering nor the command line, and a plugin includes neither
# the rendering nor the command line. Fails naming every include that crosses.
# usage: check_seams.sh SOURCE_DIR
set -u
root=$1
fail=0
check() {  # DIR REGEX WHAT
  local hits
  hits=$(grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($2)/" "$root/$1" --include='*.h' --include='*.cpp')
  if [ -n "$hits" ]; then
    echo "$1/ includes $3:"
    echo "$hits"
    fail=1
  fi
}
check src 'hydrostatic|plugins|render|cli' 'what sits above it (a plugin, render/ or cli/)'
check plugins 'render|cli' 'render/ or cli/'
[ $fail = 0 ] && echo "src/ and plugins/ include nothing above them"
exit $fail
