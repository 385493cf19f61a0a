# Sourced by scripts/setup-deps.sh: a private apt configuration for one extra suite.
# The mirror URI is read from this machine's own apt sources, never written into the repo.

# Print the first Debian mirror URI configured on this machine (deb822 or one-line format).
apt_mirror_uri() {
  local f uri=""
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    uri=$(awk '/^URIs:/ { for (i = 2; i <= NF; i++) if ($i !~ /security/) { print $i; exit } }' "$f")
    [ -n "$uri" ] && break
  done
  if [ -z "$uri" ]; then
    for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
      [ -f "$f" ] || continue
      uri=$(awk '$1 == "deb" && $0 !~ /security/ { for (i = 2; i <= NF; i++) if ($i ~ /:\/\//) { print $i; exit } }' "$f")
      [ -n "$uri" ] && break
    done
  fi
  [ -n "$uri" ] || { echo "setup: no Debian mirror found in /etc/apt/sources*" >&2; return 1; }
  echo "$uri"
}

# apt_private DIR TYPE SUITE: make DIR an apt root for "TYPE URI SUITE main", update its lists,
# and print the -c option file to pass to apt-get. Signatures are checked with Debian's keyring.
apt_private() {
  local dir=$1 type=$2 suite=$3 uri
  uri=$(apt_mirror_uri) || return 1
  mkdir -p "$dir/lists/partial" "$dir/archives/partial" "$dir/etc/preferences.d" "$dir/etc/sources.list.d"
  echo "$type [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $uri $suite main" > "$dir/etc/sources.list"
  cat > "$dir/apt.conf" <<CONF
Dir::Etc::SourceList "$dir/etc/sources.list";
Dir::Etc::SourceParts "$dir/etc/sources.list.d";
Dir::Etc::Preferences "$dir/etc/preferences";
Dir::Etc::PreferencesParts "$dir/etc/preferences.d";
Dir::State::Lists "$dir/lists";
Dir::Cache "$dir/cache";
Dir::Cache::Archives "$dir/archives";
Dir::State::status "/var/lib/dpkg/status";
APT::Get::AllowUnauthenticated "false";
APT::Sandbox::User "root";
CONF
  mkdir -p "$dir/cache"
  apt-get -c "$dir/apt.conf" -qq update >&2 || return 1
  echo "$dir/apt.conf"
}
