# The compiled part of smc_depth; its names are those of the package (see __init__.pyi).
from smc_depth import *  # noqa: F401,F403
