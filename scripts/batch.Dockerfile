# The `rignet` CLI for batch rigging (docs/BATCH.md): Node 20 and the npm package, installed from
# the tarball `npm pack` makes (the built CLI, lib/node/cli.js, with the wasm core and the networks)
# with its production dependencies and the native onnxruntime. Nothing is fetched at run time: the pods can run with no egress.
#
#   docker build -f scripts/batch.Dockerfile -t rignet-batch .
#   docker run --rm --network none -v "$PWD/assets:/assets:ro" -v "$PWD/rigged:/rigged" \
#     rignet-batch rig /assets -o /rigged --jobs 2
FROM node:20-slim AS pack
WORKDIR /src
COPY package.json package-lock.json ./
RUN npm ci --ignore-scripts
COPY . .
RUN npm pack --pack-destination /pack

FROM node:20-slim
WORKDIR /opt/rignet
ENV NODE_ENV=production
COPY --from=pack /pack/ /pack/
# onnxruntime-node, the optional native runtime, with its CPU build only (no CUDA download).
RUN ONNXRUNTIME_NODE_INSTALL=skip npm install --omit=dev --no-audit --no-fund /pack/rignet-web-*.tgz three onnxruntime-node@~1.31.1 \
  && rm -rf /pack && npm cache clean --force

# Smoke test at build time: the built-in sample, rigged offline.
RUN node node_modules/rignet-web/bin/rignet.mjs rig -o /tmp/smoke.glb && rm -rf /tmp/*

USER node
ENTRYPOINT ["node", "/opt/rignet/node_modules/rignet-web/bin/rignet.mjs"]
CMD ["--help"]
