# The `rignet` CLI for batch rigging (docs/BATCH.md): Node 20, the package's production
# dependencies, the TypeScript sources (run through tsx, as bin/rignet.mjs does), the built wasm
# core and the trained networks. Nothing is fetched at run time: the pods can run with no egress.
#
#   docker build -f scripts/batch.Dockerfile -t rignet-batch .
#   docker run --rm --network none -v "$PWD/assets:/assets:ro" -v "$PWD/rigged:/rigged" \
#     rignet-batch rig /assets -o /rigged --jobs 2
FROM node:20-slim

WORKDIR /opt/rignet
ENV NODE_ENV=production
COPY package.json package-lock.json ./
RUN npm ci --omit=dev --ignore-scripts && npm cache clean --force

COPY bin/ bin/
COPY web/src/ web/src/
COPY web/public/samples/ web/public/samples/
COPY wasm/dist/ wasm/dist/
COPY models/onnx/ models/onnx/

# Smoke test at build time: the built-in sample, rigged offline.
RUN node bin/rignet.mjs rig -o /tmp/smoke.glb && rm -rf /tmp/*

# tsx keeps its compile cache in $TMPDIR (/tmp): give the pods a writable /tmp (an emptyDir).
USER node
ENTRYPOINT ["node", "/opt/rignet/bin/rignet.mjs"]
CMD ["--help"]
