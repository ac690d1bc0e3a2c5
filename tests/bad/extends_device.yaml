kind: task
extends: /dev/urandom
name: extends_device
