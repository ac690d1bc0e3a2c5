name: what_am_i
goal: "true"
