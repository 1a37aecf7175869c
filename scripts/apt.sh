# Sourced by scripts/build-win64.sh and scripts/test-win64.sh.
#
# apt_install PACKAGE…: installs Debian packages when this runs as root on a
# machine with apt-get (updating the package lists and trying again when the
# first attempt fails, as on a fresh machine whose lists are empty). Returns
# 1 without installing anything otherwise, so that the caller can name what
# is missing and how to install it; returns the failure of apt-get itself.
apt_install() {
    if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null 2>&1; then
        return 1
    fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$@" >&2 ||
        { apt-get update >&2 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$@" >&2; }
}
