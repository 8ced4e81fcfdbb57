# RootNet: which predicted joint is the root, from the joints and the mesh's shape code.
# From scratch, 20 epochs of the cosine schedule (about 40 minutes on one CPU core).
net = "root"
stages = [dict(epochs=20)]
