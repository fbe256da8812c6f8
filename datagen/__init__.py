"""Data generation: labelled transitions from the planner's expansion, the optimizer in the loop.

Importing the package pins numpy's OpenBLAS to the kernels dataset v4 was labelled with, where the
CPU can run them and numpy is not loaded yet (:mod:`datagen.blas`), so that a rebuild on another
machine repeats the rows bit for bit.
"""

from datagen.blas import pin as _pin

_pin()
