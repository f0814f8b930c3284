# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""For the scripts run by `blender --python` (the benchmark, the figure, the UI test): each runs
again in a Blender of its own whose user directory is temporary, and installs the add-on there
from its zip as a user does, so that none of them touches the machine's Blender configuration."""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile

import bpy

_MARKER = "ISK_FRESH_BLENDER_DIR"


def script_arguments():
    """The arguments after `--` on Blender's command line."""
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def argument_parser(prog):
    """A parser of the script's arguments, with the add-on's zip (--zip) they all need."""
    parser = argparse.ArgumentParser(prog=prog)
    parser.add_argument("--zip", required=True, help="the add-on's zip, <build>/blender/isometric_shape_keys.zip")
    return parser


def run_in_fresh_blender(script, blender_options):
    """In the fresh Blender: returns its temporary directory. Otherwise starts one with
    `blender_options` running `script` with the same arguments, and exits with its status once
    it is done (the temporary directory removed)."""
    if _MARKER in os.environ:
        return os.environ[_MARKER]
    tmp = tempfile.mkdtemp(prefix="isometric_shape_keys_")
    env = dict(os.environ, BLENDER_USER_SCRIPTS=os.path.join(tmp, "scripts"),
               BLENDER_USER_CONFIG=os.path.join(tmp, "config"), **{_MARKER: tmp})
    try:
        status = subprocess.call([bpy.app.binary_path] + list(blender_options) +
                                 ["--python", os.path.abspath(script), "--"] + script_arguments(), env=env)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    sys.stdout.flush()
    os._exit(status)  # Blender's own exit would print "Blender quit" after the script's last line


def install_add_on(zip_path):
    bpy.ops.preferences.addon_install(filepath=os.path.abspath(zip_path), overwrite=True)
    bpy.ops.preferences.addon_enable(module="isometric_shape_keys")
