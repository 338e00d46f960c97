# Sourced by run-in-vcan: prepares (once, cached) and boots the vcan VM for an architecture.
# Recipe: ../shared/docs/platform.md (Debian's kernel under QEMU, busybox initramfs, 9p shares).

vm_cache=${BIRP_VCAN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/birp-vcan}
vm_repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

# Per-architecture facts: QEMU package and command, console, and the modules to load, in order
# (on arm64 the virtio core is built into the kernel).
vm_facts() {
  local arch=$1
  local can=(can can-raw can-dev vcan can-bcm)
  local ninep=(netfs fscache 9pnet 9pnet_virtio 9p)
  case $arch in
    amd64)
      vm_qemu_package=qemu-system-x86
      vm_qemu=(qemu-system-x86_64)
      vm_console=ttyS0
      vm_modules=("${can[@]}" virtio_ring virtio virtio_pci_legacy_dev virtio_pci_modern_dev
                  virtio_pci "${ninep[@]}") ;;
    arm64)
      vm_qemu_package=qemu-system-arm
      vm_qemu=(qemu-system-aarch64 -M virt -cpu cortex-a53)
      vm_console=ttyAMA0
      vm_modules=("${can[@]}" virtio_pci_legacy_dev virtio_pci_modern_dev virtio_pci "${ninep[@]}") ;;
    *) echo "run-in-vcan: unsupported architecture $arch (amd64, arm64)" >&2; return 1 ;;
  esac
}

# The Debian kernel version that linux-image-<arch> points at (for arm64, the foreign
# architecture is added to dpkg first).
vm_kernel_version() {
  local arch=$1 meta
  if [ "$arch" != "$(dpkg --print-architecture)" ] &&
     ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
    dpkg --add-architecture "$arch" && apt-get update -qq
  fi
  meta=linux-image-$arch
  [ "$arch" != "$(dpkg --print-architecture)" ] && meta+=":$arch"
  local dep
  dep=$(apt-cache depends "$meta" 2>/dev/null | sed -n 's/^ *Depends: linux-image-\([0-9][^ :]*\)-'"$arch"'.*/\1/p' | head -1)
  if [ -z "$dep" ]; then
    apt-get update -qq
    dep=$(apt-cache depends "$meta" | sed -n 's/^ *Depends: linux-image-\([0-9][^ :]*\)-'"$arch"'.*/\1/p' | head -1)
  fi
  [ -n "$dep" ] || { echo "run-in-vcan: no linux-image-$arch in apt's lists" >&2; return 1; }
  echo "$dep"
}

# Downloads the kernel package and busybox once, and (re)builds the initramfs when guest-init or
# the module list changed. Leaves vm_dir pointing at the cached kernel and vm_initrd at the image.
vm_prepare() {
  local arch=$1
  vm_facts "$arch" || return 1
  source "$vm_repo/scripts/lib/packages.sh"
  require_packages "$vm_qemu_package" busybox-static cpio || return 1
  mkdir -p "$vm_cache"
  exec {lock}>"$vm_cache/$arch.lock"
  flock "$lock"
  if [ ! -e "$vm_cache/$arch/current/vmlinuz" ]; then
    local kver work
    kver=$(vm_kernel_version "$arch") || return 1
    echo "run-in-vcan: first use: fetching Debian's kernel $kver-$arch into $vm_cache" >&2
    work=$(mktemp -d)
    local suffix=""
    [ "$arch" != "$(dpkg --print-architecture)" ] && suffix=":$arch"
    (cd "$work" && apt-get download -q "linux-image-$kver-$arch$suffix" "busybox-static$suffix" 2>&1 |
       grep -v 'unsandboxed') || { rm -rf "$work"; return 1; }
    dpkg -x "$work"/linux-image-*.deb "$work/kernel" && dpkg -x "$work"/busybox-static_*.deb "$work/busybox" ||
      { rm -rf "$work"; return 1; }
    local dest="$vm_cache/$arch/$kver"
    mkdir -p "$dest/modules"
    cp "$work"/kernel/boot/vmlinuz-* "$dest/vmlinuz"
    find "$work/kernel/lib/modules" -name '*.ko' -exec cp {} "$dest/modules/" \;
    cp "$work/busybox/bin/busybox" "$dest/busybox"
    rm -rf "$work"
    ln -sfn "$kver" "$vm_cache/$arch/current"
  fi
  vm_dir="$vm_cache/$arch/current"
  local key
  key=$(cat "$vm_repo/tests/vcan/guest-init" <(printf '%s\n' "${vm_modules[@]}") | sha256sum | cut -c1-16)
  vm_initrd="$vm_dir/initrd-$key.gz"
  if [ ! -e "$vm_initrd" ]; then
    local root m
    root=$(mktemp -d)
    mkdir -p "$root/bin" "$root/modules"
    cp "$vm_dir/busybox" "$root/bin/busybox"
    cp "$vm_repo/tests/vcan/guest-init" "$root/init"
    for m in "${vm_modules[@]}"; do
      if [ -e "$vm_dir/modules/$m.ko" ]; then
        cp "$vm_dir/modules/$m.ko" "$root/modules/" && echo "$m" >> "$root/modules.order"
      elif [ "$arch" = amd64 ]; then
        echo "run-in-vcan: module $m missing from the kernel package" >&2; rm -rf "$root"; return 1
      fi
    done
    (cd "$root" && find . | cpio -o -H newc --quiet | gzip -1) > "$vm_initrd.part" && mv "$vm_initrd.part" "$vm_initrd"
    rm -rf "$root"
  fi
  if [ "$arch" != "$(dpkg --print-architecture)" ]; then
    vm_fetch_can_utils "$arch" || { flock -u "$lock"; return 1; }
  fi
  flock -u "$lock"
}

# Another architecture's can-utils (candump, cangen, ...), unpacked once into the cache: the
# host's cannot run in that VM, and the two architectures' packages do not co-install. Leaves
# vm_can_utils at its bin folder, which run-in-vcan puts first on the command's PATH.
vm_fetch_can_utils() {
  local arch=$1 dest="$vm_cache/$1/can-utils" work
  if [ ! -x "$dest/usr/bin/candump" ]; then
    echo "run-in-vcan: first use: fetching can-utils:$arch into $vm_cache" >&2
    work=$(mktemp -d)
    # A failed download shows as dpkg having no package to unpack.
    (cd "$work" && apt-get download -q "can-utils:$arch" 2>&1 | { grep -v 'unsandboxed' || true; })
    if ! dpkg -x "$work"/can-utils_*.deb "$work/unpacked"; then
      rm -rf "$work"
      return 1
    fi
    rm -rf "$dest" && mv "$work/unpacked" "$dest"
    rm -rf "$work"
  fi
  vm_can_utils="$dest/usr/bin"
}

# vm_run ARCH TIMEOUT DIR... -- COMMAND...: boots, runs COMMAND in DIR[0] with this environment,
# exits with its status.
vm_run() {
  local arch=$1 timeout_s=$2; shift 2
  local writable=()
  while [ "$1" != -- ]; do writable+=("$1"); shift; done
  shift
  local run
  run=$(mktemp -d /tmp/birp-vcan.XXXXXX)
  vm_rundir=$run
  trap 'rm -rf "$vm_rundir"' EXIT
  echo "$run" > "$run/rundir"
  # amd64 chroots into the host's root; another architecture cannot run the host's programs and
  # stays in the initramfs (busybox) with the host's folders bound in and its cross libraries.
  if [ "$arch" = "$(dpkg --print-architecture)" ]; then echo chroot; else echo direct; fi > "$run/mode"
  # A POSIX sh script (busybox runs it too): single-quoted values survive any content.
  quote() { printf "'%s'" "$(printf '%s' "$1" | sed "s/'/'\\\\''/g")"; }
  {
    echo "cd $(quote "${writable[0]}") || exit 125"
    local name
    while IFS= read -r name; do
      case $name in BASHOPTS|SHELLOPTS|PWD|OLDPWD|SHLVL|_|TMPDIR|BASH_*) continue ;; esac
      echo "export $name=$(quote "${!name}")"
    done < <(compgen -e)
    echo "export BIRP_CAN_IF=vcan0"
    printf 'exec'; for a in "$@"; do printf ' %s' "$(quote "$a")"; done; echo
  } > "$run/run.sh"
  local shares=() i=0 dir
  : > "$run/mounts"
  for dir in "${writable[@]}"; do
    [ "$dir" = / ] && continue
    echo "share$i $dir" >> "$run/mounts"
    shares+=(-virtfs "local,path=$dir,mount_tag=share$i,security_model=none,multidevs=remap")
    i=$((i + 1))
  done
  local status=0
  # One CPU: with two, vcan reordered a sender's frames when it moved between CPUs (each CPU
  # delivers from its own backlog), and readers fell behind writers.
  timeout -k 10 "$timeout_s" "${vm_qemu[@]}" -nographic -no-reboot -nic none -m 1024 -smp 1 \
    -kernel "$vm_dir/vmlinuz" -initrd "$vm_initrd" \
    -append "console=$vm_console quiet loglevel=3 panic=-1" \
    -virtfs local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap \
    -virtfs "local,path=$run,mount_tag=out,security_model=none,multidevs=remap" \
    "${shares[@]}" </dev/null |
    sed -u -e 's/\r//g' -e 's/\x1bc//g' -e 's/\x1b\[[0-9;?]*[a-zA-Z]//g' -e '/^SeaBIOS/d' -e '/^Booting from ROM/d' ||
    status=$?
  if [ ! -s "$run/status" ]; then
    echo "run-in-vcan: the $arch VM ended without reporting an exit status (qemu status $status;" \
         "timeout ${timeout_s}s)" >&2
    return 125
  fi
  return "$(cat "$run/status")"
}
