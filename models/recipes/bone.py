# BoneNet (connectivity): the probability that two predicted joints share a bone, from the joints,
# the mesh's shape code and the fraction of the straight segment between them that lies outside.
# From scratch, 20 epochs of the cosine schedule (about 40 minutes on one CPU core).
net = "bone"
stages = [dict(epochs=20)]
