,name: s
scenarios: [../scenarios/room.yaml]
