# Flagstick server image: the game on embedded defaults, uploads in /data.
FROM node:20-bookworm-slim

WORKDIR /app
ENV NODE_ENV=production
COPY package.json package-lock.json ./
# gl (headless-gl) is optional and only for the GPU tests: never in the image.
RUN npm ci --omit=dev --omit=optional && npm cache clean --force

COPY server ./server
COPY client ./client
COPY shared ./shared
COPY shaders ./shaders
COPY levels ./levels
# The level guide, served at /help/levels (the rest of docs/ is not in the image).
COPY docs/levels.md ./docs/levels.md

RUN mkdir -p /data && chown node:node /data
ENV PORT=3000 HOST=0.0.0.0 DATA_DIR=/data
VOLUME ["/data"]
EXPOSE 3000
USER node

HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 \
  CMD ["node", "-e", "fetch('http://127.0.0.1:' + process.env.PORT + '/healthz').then((r) => process.exit(r.ok ? 0 : 1), () => process.exit(1))"]

# node as PID 1 receives SIGTERM from `docker stop` and shuts down gracefully. Its flags are
# server/node-flags.js's, as `npm start`'s are.
CMD ["node", "--v8-pool-size=1", "server/index.js"]
