# The Windup CLI in a small image (issue 12: one Kubernetes Indexed Job pod or any container = one shard).
#   docker build -t windup .
#   docker run --rm -v "$PWD/shards:/shards" windup sweep --creature public/creatures/luxo.json \
#     --gait public/gaits/luxo-hop.json --param joints.A2.actuator.kp --from 0.02 --to 0.2 --steps 64 \
#     --workers 1 --shard 0/4 --out /shards
# Two stages: the build stage installs the lock's dependencies (esbuild and tsx among them) and
# bundles the CLI (npm run build:cli: windup.mjs, its worker entries and the shipped creatures, with
# d3, seedrandom, zod and fflate inside); the runtime image holds that folder, the example files in
# public/ and node — no node_modules, no tsx, no TypeScript sources.
FROM node:20-slim AS build
WORKDIR /windup
COPY package.json package-lock.json ./
RUN npm ci --no-audit --no-fund
COPY tsconfig.json ./
COPY src ./src
COPY public ./public
RUN npm run build:cli

FROM node:20-slim
WORKDIR /windup
COPY --from=build /windup/dist-cli ./dist-cli
COPY public ./public
USER node
ENTRYPOINT ["node", "/windup/dist-cli/windup.mjs"]
