# SkinNet: weights over each vertex's 5 nearest bones by volumetric geodesic distance, one shared
# head scoring each bone. From scratch, 40 epochs of the cosine schedule (about 4 minutes an epoch
# on one CPU core).
net = "skin"
stages = [dict(epochs=40, lr=1e-3)]
