#!/usr/bin/env bash
# apt-install-missing.sh PACKAGE...: installs (apt-get, as root or with sudo) those of the Debian
# packages given that are not installed yet; prints what it installs, or that all are present.
# What deploy/install-deps.sh, deploy/fuzz.sh, deploy/sanitize.sh and tests/slurm/start-cluster.sh
# use to add packages.
set -euo pipefail

missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "apt-install-missing: all $# packages present"
  exit 0
fi
echo "apt-install-missing: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
# Another apt-get may hold the lock (CI images, other jobs): wait for it instead of failing.
"${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=300 update -qq
"${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=300 install -y -qq --no-install-recommends "${missing[@]}"
