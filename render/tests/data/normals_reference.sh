#!/bin/sh
# Renders normals_reference.pov for every pattern and light and prints the 16-bit linear
# pixel values (see render/tests/noise_normals_reference.rs for the format).
W=32
for P in 1 2 3 4 5 6 7; do for LI in 1 2 3; do
  povray +Inormals_reference.pov +Oout.ppm +FP16 File_Gamma=1.0 +W$W +H$W -D -V \
    Declare=Pattern=$P Declare=Light=$LI >/dev/null 2>&1
  echo "R $P $LI $W $W"
  python3 normals_readppm.py out.ppm
done; done
rm -f out.ppm
