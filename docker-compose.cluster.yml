# A Flagstick cluster (docs/hosting.md, "Cluster"): Redis with an append-only file, three
# Flagstick replicas on it, and HAProxy in front, round-robin with no sticky sessions.
#   docker compose -f docker-compose.cluster.yml up -d --build   then open http://localhost:8080
# A replica that dies is replaced by Docker (restart) and its rooms are adopted by the
# others within seconds; `docker compose restart flagstick` is a rolling restart.
services:
  redis:
    image: redis:7
    restart: unless-stopped
    command: ['redis-server', '--appendonly', 'yes', '--appendfsync', 'everysec']
    volumes:
      - redis-data:/data
    healthcheck:
      test: ['CMD', 'redis-cli', 'ping']
      interval: 5s
      timeout: 3s
      start_period: 5s
      retries: 5

  flagstick:
    build: .
    image: flagstick:latest
    restart: unless-stopped
    deploy:
      replicas: 3
    environment:
      PORT: '3000'
      HOST: '0.0.0.0'
      REDIS_URL: redis://redis:6379
      # NODE_ID defaults to the container's hostname and pid: unique per replica.
      TRUST_PROXY: '1'
      LOG_LEVEL: info
    depends_on:
      redis:
        condition: service_healthy
    healthcheck:
      test:
        - CMD
        - node
        - -e
        - "fetch('http://127.0.0.1:3000/healthz').then((r) => process.exit(r.ok ? 0 : 1), () => process.exit(1))"
      interval: 10s
      timeout: 5s
      start_period: 10s
      retries: 3
    # A stopped replica drains: its rooms are handed over before it exits.
    stop_grace_period: 15s

  haproxy:
    image: haproxy:2.8
    restart: unless-stopped
    ports:
      - '8080:80'
    volumes:
      - ./deploy/haproxy.cfg:/usr/local/etc/haproxy/haproxy.cfg:ro
    depends_on:
      flagstick:
        condition: service_started
    healthcheck:
      test:
        - CMD
        - bash
        - -c
        - "exec 3<>/dev/tcp/127.0.0.1/80 && printf 'GET /haproxy-health HTTP/1.0\\r\\n\\r\\n' >&3 && grep -q ' 200 ' <&3"
      interval: 10s
      timeout: 3s
      retries: 3

volumes:
  redis-data:
