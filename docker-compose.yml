# One Flagstick server with a persistent volume for uploaded levels.
#   docker compose up -d      then open http://localhost:3000
services:
  flagstick:
    build: .
    image: flagstick:latest
    restart: unless-stopped
    ports:
      - '3000:3000'
    environment:
      PORT: '3000'
      HOST: '0.0.0.0'
      DATA_DIR: /data
      LOG_LEVEL: info
    volumes:
      - flagstick-data:/data
    healthcheck:
      test:
        - CMD
        - node
        - -e
        - "fetch('http://127.0.0.1:3000/healthz').then((r) => process.exit(r.ok ? 0 : 1), () => process.exit(1))"
      interval: 30s
      timeout: 5s
      start_period: 10s
      retries: 3
    stop_grace_period: 10s

volumes:
  flagstick-data:
