"""Procedural sample characters: a skeleton, an implicit body around it, a mesh, skin weights, a GLB.

Made by our own code from nothing but the definitions here, so the web app can ship rigged samples
whose licence is ours and whose ground-truth rig is exact. The driver is scripts/make_samples.py.
"""
