#!/usr/bin/env python3
"""Prints a base port P such that P .. P+N-1 are free on 127.0.0.1 (N = argv[1], default 8).

Used by the loopback scripts (deploy/local/stack.sh users: clients/load/measure.sh,
clients/load/soak.sh, tests/deploy/deploy_test.sh) to start servers on free ports.
Exits 1 when no such range was found in 200 tries.
"""
import random
import socket
import sys

count = int(sys.argv[1]) if len(sys.argv) > 1 else 8
for _ in range(200):
    base = random.randint(20000, 60000)
    socks = []
    try:
        for port in range(base, base + count):
            s = socket.socket()
            socks.append(s)
            s.bind(("127.0.0.1", port))
        print(base)
        sys.exit(0)
    except OSError:
        pass
    finally:
        for s in socks:
            s.close()
sys.exit(1)
