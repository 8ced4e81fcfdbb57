# SkinNet: weights over each vertex's 5 nearest bones by volumetric geodesic distance, one shared
# head scoring each bone; leaf bones as segments to their tails (FeatureConfig.leaf_tail_*, the
# cache's setting, which export writes into the network). From scratch, 40 epochs of the cosine
# schedule (about 4-6 minutes an epoch on one CPU core).
net = "skin"
stages = [dict(epochs=40, lr=1e-3)]
