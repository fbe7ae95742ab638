"""The Prolog half of eos-bridge: this folder ships as ``eos_bridge.prolog``.

Only the ``.pl`` and ``.plt`` files here matter; this file exists so that the folder
installs as package data and the engine can find it from the installed package.
"""
