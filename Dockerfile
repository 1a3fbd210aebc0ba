# The Windup CLI in a small image (issue 12: one Kubernetes Indexed Job pod or any container = one shard).
#   docker build -t windup .
#   docker run --rm -v "$PWD/shards:/shards" windup sweep --creature public/creatures/luxo.json \
#     --gait public/gaits/luxo-hop.json --param joints.A2.actuator.kp --from 0.02 --to 0.2 --steps 64 \
#     --workers 1 --shard 0/4 --out /shards
FROM node:20-slim
WORKDIR /windup
COPY package.json package-lock.json ./
# The CLI runs its TypeScript sources (and its worker threads' .mjs entries) through tsx: a run-time
# need, though package.json lists it among the devDependencies. So the production dependencies come
# from the lock (npm ci --omit=dev: d3, seedrandom, zod) and tsx, at the lock's version, is installed
# on its own in /opt/tsx and linked in (the workers import tsx/esm/api from the sources); vite,
# vitest, playwright, three and the type packages stay out of the image.
RUN npm ci --omit=dev --no-audit --no-fund \
 && npm install --prefix /opt/tsx --no-audit --no-fund "tsx@$(node -p "require('./package-lock.json').packages['node_modules/tsx'].version")" \
 && ln -s /opt/tsx/node_modules/tsx node_modules/tsx \
 && npm cache clean --force
COPY tsconfig.json ./
COPY src ./src
COPY public ./public
USER node
ENTRYPOINT ["/opt/tsx/node_modules/.bin/tsx", "src/cli/windup.ts"]
