"""Prints where an install prefix's site-packages is for this interpreter, relative to the prefix."""
import os
import sys
import sysconfig

prefix = os.path.abspath(sys.argv[1])
schemes = sysconfig.get_scheme_names()
if prefix == "/usr/local" and "posix_local" in schemes:  # Debian's pip and cmake default
    scheme, base = "posix_local", "/usr"
elif prefix == "/usr" and "deb_system" in schemes:  # Debian's own packages
    scheme, base = "deb_system", "/usr"
else:
    scheme, base = "posix_prefix", prefix
path = sysconfig.get_path("platlib", scheme, vars={"platbase": base, "base": base})
print(os.path.relpath(path, prefix))
