Subclass p3dx
DistConvFactor 0.4912 ; recalibrated
