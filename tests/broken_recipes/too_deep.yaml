# expect: 59:99: error: task tree is deeper than 24 levels
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll make toast."
task:
  then:
    -
      then:
        -
          then:
            -
              then:
                -
                  then:
                    -
                      then:
                        -
                          then:
                            -
                              then:
                                -
                                  then:
                                    -
                                      then:
                                        -
                                          then:
                                            -
                                              then:
                                                -
                                                  then:
                                                    -
                                                      then:
                                                        -
                                                          then:
                                                            -
                                                              then:
                                                                -
                                                                  then:
                                                                    -
                                                                      then:
                                                                        -
                                                                          then:
                                                                            -
                                                                              then:
                                                                                -
                                                                                  then:
                                                                                    -
                                                                                      then:
                                                                                        -
                                                                                          then:
                                                                                            -
                                                                                              then:
                                                                                                -
                                                                                                  then:
                                                                                                    -
                                                                                                      pick_and_place: {object: Bread1, to: plate}
