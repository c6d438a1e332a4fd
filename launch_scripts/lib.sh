# Sourced by the launch scripts: what they share.  Expects $here (the repository root).

# Installs and builds unless WINDLOADS_SKIP_SETUP=1 (scripts that call other scripts set it);
# sets $bin to the build folder (WINDLOADS_BIN overrides).
windloads_prepare() {
  [[ "${WINDLOADS_SKIP_SETUP:-0}" == 1 ]] || "$here/launch_scripts/setup.sh" >/dev/null
  bin="${WINDLOADS_BIN:-$here/build}"
}

# Prints the script's header comment, lines 2..$1, as its --help.
windloads_help() {
  sed -n "2,$1p" "$0" | sed 's/^# \{0,1\}//'
}
