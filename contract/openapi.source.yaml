openapi: 3.1.0
info:
  title: aerod
  version: 0.1.0
  summary: Rocket aerodynamics over HTTP/JSON.
  description: |
    A stateless daemon that computes the aerodynamics of fin-stabilised rocket
    vehicles: Barrowman's method and the ESDU-based extended method of R.
    Newlands' "Rocketry aerodynamics" (Aspirespace), with a centre-of-pressure
    breakdown per component, static margins and warnings. The command line
    `aerod analyze FILE` and `aerod validate FILE` read the same request and
    print the same replies (exit status 0 success, 2 bad input, 1 internal
    error).

    Conventions: positions are measured from the nose tip, aft positive, in
    the request's length unit (`vehicle.units`, required), which the reply
    echoes as `units`; areas in that unit squared and volumes in it cubed;
    coefficients on the reference area pi d^2/4 and reference length d;
    CN_alpha per radian; angles in degrees; static margins in calibres
    (multiples of d) and per cent of the vehicle length. Tables are columnar:
    one array per quantity, aligned with `extended.mach` or
    `extended.alpha.alpha_deg`.

    Errors: every 4xx and 5xx reply with a body is an error document
    (schemas/error.json) with a stable code, a message and the RFC 6901
    pointer of the request field at fault. A path that is not listed here
    gets 404 `not_found`; a method a path does not serve gets 405
    `method_not_allowed` with an `Allow` header; a `Transfer-Encoding` other
    than exactly `chunked` gets 400 `bad_transfer_encoding`; a head that
    RFC 9112 cannot delimit safely (a header name that is not a token, as
    with a space before its colon or a folded line; Content-Length twice;
    Content-Length with Transfer-Encoding; Host twice, or none in HTTP/1.1)
    gets 400 `bad_framing`; a body larger than `--max-body` (default
    262144 bytes) gets 413 `body_too_large`, on any path, a chunked one as
    soon as it crosses the limit. An absolute-form target
    (`http://host/v1/analyze`) is served as its path. libmicrohttpd 0.9.75
    answers a few malformed heads itself, before aerod sees them, with its
    own HTML page (not JSON): a request line or headers larger than
    `--connection-memory` (414, 431), an unknown HTTP version (505), a
    malformed request line or chunk (400), and a Content-Length that is not
    digits (400) or at least 2^64 (413). Each closes the connection.

    Compression: a reply of 1024 bytes or more is sent with
    `Content-Encoding: gzip` when the request's `Accept-Encoding` takes gzip
    (RFC 9110 12.5.3), and carries `Vary: Accept-Encoding` either way; an
    embedded file's gzip'ed form has its own `ETag`.

    CORS: with `--cors-origin ORIGIN` (repeatable, `*` for any), replies
    carry `Vary: Origin` and, for an allowed `Origin`,
    `Access-Control-Allow-Origin`; every path answers an `OPTIONS` preflight
    with 204.

    The JSON Schemas (2020-12) of every body are served under
    /v1/schemas/{name} and live in schemas/ beside this file.
  license:
    name: Apache License 2.0
    identifier: Apache-2.0
security: []
servers:
  - url: http://127.0.0.1:8080
    description: "`aerod serve` with its defaults (--bind 127.0.0.1 --port 8080)"
tags:
  - name: analysis
    description: Aerodynamic analysis of a vehicle.
  - name: operations
    description: Health, readiness, metrics and version, for monitors and deployments.
  - name: contract
    description: This document and the JSON Schemas, served by the daemon itself.
  - name: page
    description: The calculator page and its files (docs/web.md).
  - name: cors
    description: CORS preflight answers.
paths:
  /v1/analyze:
    post:
      operationId: analyze
      tags: [analysis]
      summary: Analyse a vehicle
      description: |
        Validates the request, then runs Barrowman's method and the extended
        (ESDU-based) method at every Mach number and angle of attack of the
        sweep. A request with unknown keys, wrong types or values out of range
        gets 400 with every error found; a vehicle that breaks a physical rule
        (diameters that do not match, fins off the body, ...) gets 400
        `invalid_vehicle` with the rule. `drag` and `stability` blocks are
        part of the contract but not produced yet (see GET /v1/version).

        With `Accept: text/csv` (preferred over `application/json` by its q
        value; a tie, `*/*` or no Accept give JSON) the reply is one CSV
        table of the analysis, chosen by `table`: `mach` (the default; one
        header line of column names with their units, e.g. `cp_mm`, then one
        row per Mach: the extended method's CN_alpha and CP, Barrowman's,
        the static margin at each CG given, CD and its components), `alpha`
        (one row per angle of attack at the angle block's Mach) or `drag`
        (rows `mach,cd` with no header: a drag curve RocketPy reads as
        `power_off_drag`). Lengths are in the request's unit and numbers
        as in the JSON reply; an unknown value is an empty field. Errors are
        the JSON error document whatever the Accept.
      parameters:
        - name: table
          in: query
          required: false
          description: The CSV table of a `text/csv` reply (ignored for JSON; any other value gets 400 `out_of_range`).
          schema:
            type: string
            enum: [mach, alpha, drag]
            default: mach
        - name: include
          in: query
          required: false
          description: >-
            The blocks of the JSON reply, comma-separated, over the request's
            `include`: summary, vehicle, barrowman, extended, at_mach, drag,
            stability, warnings, uncertainty (default every block but at_mach
            and uncertainty; uncertainty is the stability block with the
            margins' sensitivities and changes).
            `include=summary` is the short reply. An unknown name gets 400
            `out_of_range`.
          schema:
            type: string
            pattern: '^(summary|vehicle|barrowman|extended|at_mach|drag|stability|warnings|uncertainty)(,(summary|vehicle|barrowman|extended|at_mach|drag|stability|warnings|uncertainty))*$'
          example: summary,at_mach
        - name: min_severity
          in: query
          required: false
          description: >-
            The least severity of the reply's warnings, over the request's
            `min_severity` (default warning: infos are withheld and counted in
            summary.warnings.withheld). Any other value gets 400 `out_of_range`.
          schema:
            type: string
            enum: [info, warning, error]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: ../schemas/request.json
            examples:
              alpha3:
                summary: A small three-fin model rocket (tests/data/alpha3.json)
                value:
                  {
                    "vehicle": {
                      "name": "Small three-fin model rocket",
                      "units": "mm",
                      "nose": {"shape": "tangent_ogive", "length": 70, "diameter": 24},
                      "body": [{"type": "tube", "length": 230, "diameter": 24}],
                      "fin_sets": [
                        {
                          "count": 3,
                          "root_chord": 50,
                          "tip_chord": 30,
                          "span": 50,
                          "sweep_length": 20,
                          "thickness": 2.4,
                          "position": 250,
                          "cross_section": "rounded"
                        }
                      ],
                      "mass": {"cg": 175, "cg_burnout": 165, "mass": 0.045, "pitch_inertia": 0.0004},
                      "surface": {"finish": "paint"}
                    },
                    "conditions": {
                      "mach": {"from": 0.1, "to": 0.5, "step": 0.1},
                      "alpha_deg": [0, 2, 4, 6, 8, 10],
                      "altitude": 0,
                      "power": "off"
                    },
                    "launch": {"wind_speed": 3.0, "rail_exit_speed": 15.0}
                  }
      responses:
        '200':
          description: The analysis, as JSON or (Accept text/csv) a CSV table.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
            Vary:
              $ref: '#/components/headers/VaryAccept'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
          content:
            application/json:
              schema:
                $ref: ../schemas/analyze-response.json
              examples:
                alpha3:
                  summary: The reply for tests/data/alpha3.json
                  value:
                    {
                      "summary": {
                        "verdict": "warn",
                        "static_margin": {
                          "calibers": 3.16535,
                          "percent": 25.3228,
                          "method": "barrowman",
                          "cg": "cg",
                          "cg_position": 175,
                          "worst_case_calibers": 2.65095,
                          "band_calibers": 0.5144,
                          "verdict_margin": "worst_case"
                        },
                        "launch": {
                          "mach": 0.1,
                          "cp": 251.581,
                          "cp_calibers": 10.4825,
                          "cn_alpha": 30.9352,
                          "method": "extended"
                        },
                        "drag": {
                          "mach": 0.3,
                          "cd": 0.814179
                        },
                        "warnings": {
                          "error": 0,
                          "warning": 5,
                          "info": 6,
                          "withheld": 6,
                          "min_severity": "warning"
                        }
                      },
                      "units": "mm",
                      "vehicle": {
                        "name": "Small three-fin model rocket",
                        "length": 300,
                        "reference_diameter": 24,
                        "reference_area": 452.389,
                        "max_diameter": 24,
                        "length_calibers": 12.5,
                        "nose": {
                          "shape": "tangent_ogive",
                          "length": 70,
                          "diameter": 24,
                          "fineness": 2.91667,
                          "volume": 17030.3,
                          "planform_area": 1126.56,
                          "planform_centroid": 43.6471
                        },
                        "body": [
                          {
                            "type": "tube",
                            "x_fore": 70,
                            "x_aft": 300,
                            "fore_diameter": 24,
                            "aft_diameter": 24,
                            "volume": 104050,
                            "planform_area": 5520,
                            "planform_centroid": 115
                          }
                        ],
                        "fin_sets": [
                          {
                            "planform_area": 2000,
                            "mid_chord_length": 50.9902,
                            "sweep_length": 20,
                            "le_sweep_deg": 21.8014,
                            "mid_chord_sweep_deg": 11.3099,
                            "aspect_ratio": 2.5,
                            "taper_ratio": 0.6,
                            "mac_length": 40.8333,
                            "mac_x": 259.167,
                            "mac_y": 22.9167,
                            "body_radius": 12
                          }
                        ]
                      },
                      "barrowman": {
                        "cn_alpha": 25.725,
                        "cp": 250.968,
                        "cp_calibers": 10.457,
                        "static_margin_calibers": 3.16535,
                        "static_margin_percent": 25.3228,
                        "static_margin_burnout_calibers": 3.58202,
                        "static_margin_burnout_percent": 28.6561,
                        "components": [
                          {
                            "name": "nose",
                            "cn_alpha": 2,
                            "cp": 32.62,
                            "cp_calibers": 1.35917
                          },
                          {
                            "name": "fin_sets[0]",
                            "cn_alpha": 23.725,
                            "cp": 269.375,
                            "cp_calibers": 11.224,
                            "interference_factor": 1.19355,
                            "fin_fin_factor": 1
                          }
                        ]
                      },
                      "extended": {
                        "variant": "corrected",
                        "mach": [
                          0.1,
                          0.2,
                          0.3,
                          0.4,
                          0.5
                        ],
                        "reynolds": [
                          698890,
                          1397780,
                          2096670,
                          2795560,
                          3494450
                        ],
                        "cn_alpha": [
                          30.9352,
                          31.0356,
                          31.2888,
                          31.6906,
                          32.2528
                        ],
                        "cp": [
                          251.581,
                          251.872,
                          252.112,
                          252.335,
                          252.604
                        ],
                        "cn_alpha_tolerance": [
                          0.119797,
                          0.119849,
                          0.119884,
                          0.119914,
                          0.119947
                        ],
                        "cp_tolerance": [
                          5.94457,
                          5.86163,
                          5.79621,
                          5.73597,
                          5.6653
                        ],
                        "static_margin_calibers": [
                          3.19085,
                          3.20299,
                          3.21299,
                          3.22229,
                          3.23351
                        ],
                        "static_margin_percent": [
                          25.5268,
                          25.6239,
                          25.7039,
                          25.7784,
                          25.8681
                        ],
                        "static_margin_burnout_calibers": [
                          3.60752,
                          3.61965,
                          3.62965,
                          3.63896,
                          3.65018
                        ],
                        "static_margin_burnout_percent": [
                          28.8602,
                          28.9572,
                          29.0372,
                          29.1117,
                          29.2015
                        ],
                        "inviscid": {
                          "cn_alpha": [
                            30.3747,
                            30.5435,
                            30.8305,
                            31.2556,
                            31.8329
                          ],
                          "cp": [
                            253.455,
                            253.513,
                            253.629,
                            253.759,
                            253.958
                          ],
                          "static_margin_calibers": [
                            3.26896,
                            3.27137,
                            3.27623,
                            3.28164,
                            3.28991
                          ]
                        },
                        "components": [
                          {
                            "name": "forebody",
                            "cn_alpha": [
                              2.00333,
                              2.00667,
                              2.01,
                              2.02,
                              2.03
                            ],
                            "cp": [
                              32.62,
                              32.62,
                              32.62,
                              32.62,
                              32.62
                            ],
                            "cn_alpha_tolerance": [
                              0.1,
                              0.1,
                              0.1,
                              0.1,
                              0.1
                            ],
                            "cp_tolerance": [
                              15,
                              15,
                              15,
                              15,
                              15
                            ]
                          },
                          {
                            "name": "crossflow",
                            "cn_alpha": [
                              0,
                              0,
                              0,
                              0,
                              0
                            ],
                            "cp": [
                              161.041,
                              161.041,
                              161.041,
                              161.041,
                              161.041
                            ],
                            "cn_alpha_tolerance": [
                              0.15,
                              0.15,
                              0.15,
                              0.15,
                              0.15
                            ],
                            "cp_tolerance": [
                              15,
                              15,
                              15,
                              15,
                              15
                            ]
                          },
                          {
                            "name": "viscous_displacement",
                            "cn_alpha": [
                              0.325676,
                              0.287067,
                              0.267658,
                              0.254738,
                              0.247096
                            ],
                            "cp": [
                              150,
                              150,
                              150,
                              150,
                              150
                            ],
                            "cn_alpha_tolerance": [
                              0.1,
                              0.1,
                              0.1,
                              0.1,
                              0.1
                            ],
                            "cp_tolerance": [
                              15,
                              15,
                              15,
                              15,
                              15
                            ]
                          },
                          {
                            "name": "viscous_friction",
                            "cn_alpha": [
                              0.234875,
                              0.205027,
                              0.190585,
                              0.180243,
                              0.172854
                            ],
                            "cp": [
                              150,
                              150,
                              150,
                              150,
                              150
                            ],
                            "cn_alpha_tolerance": [
                              0.1,
                              0.1,
                              0.1,
                              0.1,
                              0.1
                            ],
                            "cp_tolerance": [
                              15,
                              15,
                              15,
                              15,
                              15
                            ]
                          },
                          {
                            "name": "fin_sets[0]",
                            "cn_alpha": [
                              22.9972,
                              23.1313,
                              23.3613,
                              23.6977,
                              24.1575
                            ],
                            "cp": [
                              269.375,
                              269.375,
                              269.375,
                              269.375,
                              269.375
                            ],
                            "cn_alpha_tolerance": [
                              0.15,
                              0.15,
                              0.15,
                              0.15,
                              0.15
                            ],
                            "cp_tolerance": [
                              1.5,
                              1.5,
                              1.5,
                              1.5,
                              1.5
                            ]
                          },
                          {
                            "name": "carry_over[0]",
                            "cn_alpha": [
                              5.37419,
                              5.40553,
                              5.45927,
                              5.53789,
                              5.64535
                            ],
                            "cp": [
                              267.652,
                              267.637,
                              267.623,
                              267.599,
                              267.576
                            ],
                            "cn_alpha_tolerance": [
                              null,
                              null,
                              null,
                              null,
                              null
                            ],
                            "cp_tolerance": [
                              null,
                              null,
                              null,
                              null,
                              null
                            ]
                          }
                        ],
                        "fin_models": [
                          {
                            "fin_set": 0,
                            "model": "general",
                            "reason": "aspect ratio 2.5 and taper 0.6 are not the Aspire fin's (2.029 within 5 %, 0.327 within 0.05, unswept trailing edge): Diederich below Mach 0.9, linear theory above, a Hermite bridge between",
                            "k_tb": 1.15471,
                            "mach_star": 1.16619
                          }
                        ],
                        "alpha": {
                          "mach": 0.3,
                          "alpha_deg": [
                            0,
                            2,
                            4,
                            6,
                            8,
                            10
                          ],
                          "cn": [
                            0,
                            1.15301,
                            2.34403,
                            3.61039,
                            4.95167,
                            6.2913
                          ],
                          "cp": [
                            250.254,
                            250.449,
                            250.977,
                            251.246,
                            251.451,
                            251.682
                          ],
                          "static_margin_calibers": [
                            3.13557,
                            3.14372,
                            3.1657,
                            3.1769,
                            3.18545,
                            3.19509
                          ],
                          "static_margin_burnout_calibers": [
                            3.55224,
                            3.56039,
                            3.58237,
                            3.59357,
                            3.60212,
                            3.61176
                          ],
                          "components": [
                            {
                              "name": "forebody",
                              "cn": [
                                0,
                                0.0701053,
                                0.139869,
                                0.208951,
                                0.277016,
                                0.34373
                              ],
                              "cp": [
                                32.62,
                                32.62,
                                32.62,
                                32.62,
                                32.62,
                                32.62
                              ]
                            },
                            {
                              "name": "crossflow",
                              "cn": [
                                0,
                                0.0293842,
                                0.0587685,
                                0.102845,
                                0.161613,
                                0.220382
                              ],
                              "cp": [
                                161.041,
                                161.041,
                                161.041,
                                161.041,
                                161.041,
                                161.041
                              ]
                            },
                            {
                              "name": "viscous_displacement",
                              "cn": [
                                0,
                                0.00933545,
                                0.0186254,
                                0.0278246,
                                0.0368883,
                                0.0457723
                              ],
                              "cp": [
                                150,
                                150,
                                150,
                                150,
                                150,
                                150
                              ]
                            },
                            {
                              "name": "viscous_friction",
                              "cn": [
                                0,
                                0.00664727,
                                0.0132621,
                                0.0198124,
                                0.0262662,
                                0.0325919
                              ],
                              "cp": [
                                150,
                                150,
                                150,
                                150,
                                150,
                                150
                              ]
                            },
                            {
                              "name": "fin_sets[0]",
                              "cn": [
                                0,
                                0.841005,
                                1.71316,
                                2.63515,
                                3.60698,
                                4.57881
                              ],
                              "cp": [
                                269.375,
                                269.627,
                                269.879,
                                270.105,
                                270.305,
                                270.505
                              ]
                            },
                            {
                              "name": "carry_over[0]",
                              "cn": [
                                0,
                                0.196534,
                                0.400346,
                                0.615806,
                                0.842911,
                                1.07002
                              ],
                              "cp": [
                                267.623,
                                267.623,
                                267.623,
                                267.623,
                                267.623,
                                267.623
                              ]
                            }
                          ]
                        }
                      },
                      "drag": {
                        "power": "off",
                        "mach": [
                          0.1,
                          0.2,
                          0.3,
                          0.4,
                          0.5
                        ],
                        "cd": [
                          0.798038,
                          0.803721,
                          0.814179,
                          0.83116,
                          0.857812
                        ],
                        "components": [
                          {
                            "name": "skin_friction",
                            "cd": [
                              0.501106,
                              0.498419,
                              0.494005,
                              0.487955,
                              0.48039
                            ]
                          },
                          {
                            "name": "form",
                            "cd": [
                              0.0467325,
                              0.0553941,
                              0.0707468,
                              0.0944353,
                              0.129475
                            ]
                          },
                          {
                            "name": "base",
                            "cd": [
                              0.195704,
                              0.195704,
                              0.195704,
                              0.195704,
                              0.195704
                            ]
                          },
                          {
                            "name": "wave",
                            "cd": [
                              0,
                              0,
                              0,
                              0,
                              0
                            ]
                          },
                          {
                            "name": "excrescence",
                            "cd": [
                              0.0544957,
                              0.0542035,
                              0.0537235,
                              0.0530655,
                              0.0522429
                            ]
                          }
                        ],
                        "generic": {
                          "power_off": [
                            0.533,
                            0.518,
                            0.5105,
                            0.503,
                            0.4995
                          ],
                          "power_on": [
                            0.467,
                            0.458,
                            0.451,
                            0.444,
                            0.4395
                          ]
                        },
                        "reynolds": [
                          698890,
                          1397780,
                          2096670,
                          2795560,
                          3494450
                        ],
                        "transition_x": [
                          300,
                          214.626,
                          143.084,
                          107.313,
                          85.8504
                        ],
                        "excrescence_fraction": [
                          0.1,
                          0.1,
                          0.1,
                          0.1,
                          0.1
                        ]
                      },
                      "stability": {
                        "verdict": "warn",
                        "min_static_margin_calibers": 3.16535,
                        "min_static_margin_percent": 25.3228,
                        "at_mach": 0,
                        "method": "barrowman",
                        "at_cg": "cg",
                        "cg": 175,
                        "worst_case_margin_calibers": 2.65095,
                        "worst_case_at_mach": 0,
                        "worst_case_method": "barrowman",
                        "band_calibers": 0.5144,
                        "verdict_margin": "worst_case",
                        "reasons": [
                          {
                            "code": "GUST_ANGLE_HIGH",
                            "severity": "warning",
                            "message": "a gust of 3 m/s at the rail-exit speed of 15 m/s gives an angle of attack of 11.3 deg (equ. 3.2), over 5 deg: Barrowman's small-angle assumption fails and the launcher is too short; the rail-exit speed must be at least 34.3 m/s",
                            "pointer": "/launch/rail_exit_speed",
                            "source": "equ. 3.2",
                            "alpha_deg": 11.3099
                          },
                          {
                            "code": "GUST_ANGLE_OUTSIDE_SWEEP",
                            "severity": "warning",
                            "message": "the gust angle at rail exit is 11.3 deg but the angle-of-attack sweep stops at 10 deg: the margin at the gust angle is not known (extend conditions.alpha_deg)",
                            "pointer": "/conditions/alpha_deg",
                            "alpha_deg": 11.3099
                          }
                        ],
                        "thresholds": {
                          "min_margin_calibers": 1,
                          "recommended_margin_calibers": 1,
                          "weathercock_calibers": 3,
                          "slender_calibers": 20,
                          "gust_limit_deg": 5,
                          "windy_wind_speed": 3.4,
                          "jetstream_altitude": 9000,
                          "transonic_mach": [
                            0.8,
                            1.2
                          ],
                          "transonic_loss_warning_calibers": 0.5,
                          "fin_aspect_ratio": [
                            1,
                            4
                          ],
                          "fin_thickness_ratio": 0.1,
                          "boattail_separation_deg": 10
                        },
                        "recommendation": {
                          "stage": 1,
                          "profiles": [
                            {
                              "profile": "calm",
                              "from": "baseline",
                              "suggested_margin_calibers": [
                                1,
                                1.5
                              ]
                            }
                          ],
                          "governing_profile": "calm",
                          "table_margin_calibers": [
                            1,
                            1.5
                          ],
                          "length_calibers": 12.5,
                          "slender": false,
                          "slender_addition_calibers": 0,
                          "recommended_margin_calibers": 1,
                          "suggested_range_calibers": [
                            1,
                            1.5
                          ],
                          "overridden": false
                        },
                        "envelope": {
                          "mach_points": 5,
                          "max_mach_analysed": 0.5
                        },
                        "margins": [
                          {
                            "source": "cg",
                            "pointer": "/vehicle/mass/cg",
                            "cg": 175,
                            "barrowman_calibers": 3.16535,
                            "barrowman_percent": 25.3228,
                            "extended_calibers": [
                              3.19085,
                              3.20299,
                              3.21299,
                              3.22229,
                              3.23351
                            ],
                            "extended_percent": [
                              25.5268,
                              25.6239,
                              25.7039,
                              25.7784,
                              25.8681
                            ],
                            "extended_min_calibers": 3.19085,
                            "extended_min_at_mach": 0.1,
                            "extended_max_calibers": 3.23351,
                            "extended_max_at_mach": 0.5,
                            "min_calibers": 3.16535,
                            "min_percent": 25.3228,
                            "min_at_mach": 0,
                            "min_method": "barrowman",
                            "alpha": {
                              "mach": 0.3,
                              "static_margin_calibers": [
                                3.13557,
                                3.14372,
                                3.1657,
                                3.1769,
                                3.18545,
                                3.19509
                              ],
                              "min_calibers": 3.13557,
                              "min_at_alpha_deg": 0
                            }
                          },
                          {
                            "source": "cg_burnout",
                            "pointer": "/vehicle/mass/cg_burnout",
                            "cg": 165,
                            "barrowman_calibers": 3.58202,
                            "barrowman_percent": 28.6561,
                            "extended_calibers": [
                              3.60752,
                              3.61965,
                              3.62965,
                              3.63896,
                              3.65018
                            ],
                            "extended_percent": [
                              28.8602,
                              28.9572,
                              29.0372,
                              29.1117,
                              29.2015
                            ],
                            "extended_min_calibers": 3.60752,
                            "extended_min_at_mach": 0.1,
                            "extended_max_calibers": 3.65018,
                            "extended_max_at_mach": 0.5,
                            "min_calibers": 3.58202,
                            "min_percent": 28.6561,
                            "min_at_mach": 0,
                            "min_method": "barrowman",
                            "alpha": {
                              "mach": 0.3,
                              "static_margin_calibers": [
                                3.55224,
                                3.56039,
                                3.58237,
                                3.59357,
                                3.60212,
                                3.61176
                              ],
                              "min_calibers": 3.55224,
                              "min_at_alpha_deg": 0
                            }
                          }
                        ],
                        "uncertainty": {
                          "propagation": "linear",
                          "step_calibers": 0.001,
                          "combination": "root_sum_square",
                          "points": {
                            "method": [
                              "barrowman",
                              "extended",
                              "extended",
                              "extended",
                              "extended",
                              "extended"
                            ],
                            "mach": [
                              0,
                              0.1,
                              0.2,
                              0.3,
                              0.4,
                              0.5
                            ],
                            "cp": [
                              250.968,
                              251.581,
                              251.872,
                              252.112,
                              252.335,
                              252.604
                            ],
                            "margin_calibers": [
                              3.16535,
                              3.19085,
                              3.20299,
                              3.21299,
                              3.22229,
                              3.23351
                            ],
                            "worst_case_calibers": [
                              2.65095,
                              2.67625,
                              2.68839,
                              2.69839,
                              2.70769,
                              2.71891
                            ],
                            "band_calibers": [
                              0.5144,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146
                            ],
                            "method_band_calibers": [
                              0.5144,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146
                            ],
                            "method_band_source": [
                              "validation",
                              "validation",
                              "validation",
                              "validation",
                              "validation",
                              "validation"
                            ],
                            "input_band_calibers": [
                              0,
                              0,
                              0,
                              0,
                              0,
                              0
                            ]
                          }
                        },
                        "gust": {
                          "wind_speed": 3,
                          "gust_speed": 3,
                          "limit_deg": 5,
                          "min_rail_exit_speed": 34.2902,
                          "rail_exit_speed": 15,
                          "angle_deg": 11.3099,
                          "over_limit": true
                        },
                        "damping": {
                          "speed": 15,
                          "speed_source": "launch.rail_exit_speed",
                          "guarded_speed": 15,
                          "mach": 0.0440795,
                          "density": 1.225,
                          "cg": 175,
                          "cn_alpha": 30.9828,
                          "cm_alpha": -98.4538,
                          "dynamic_pressure": 137.812,
                          "corrective_moment_coefficient": 0.147314,
                          "damping_moment_coefficient": 0.00121183,
                          "terms": [
                            {
                              "name": "forebody",
                              "cn_alpha": 2.00147,
                              "cp": 32.62,
                              "arm": -142.38,
                              "corrective_moment": -0.0177664,
                              "damping_moment": 0.000168638
                            },
                            {
                              "name": "crossflow",
                              "cn_alpha": 0,
                              "cp": 161.041,
                              "arm": -13.9586,
                              "corrective_moment": 0,
                              "damping_moment": 0
                            },
                            {
                              "name": "viscous_displacement",
                              "cn_alpha": 0.37732,
                              "cp": 150,
                              "arm": -25,
                              "corrective_moment": -0.000588099,
                              "damping_moment": 9.80165e-07
                            },
                            {
                              "name": "viscous_friction",
                              "cn_alpha": 0.276469,
                              "cp": 150,
                              "arm": -25,
                              "corrective_moment": -0.00043091,
                              "damping_moment": 7.18184e-07
                            },
                            {
                              "name": "fin_sets[0]",
                              "cn_alpha": 22.9616,
                              "cp": 269.375,
                              "arm": 94.375,
                              "corrective_moment": 0.135102,
                              "damping_moment": 0.000850014
                            },
                            {
                              "name": "carry_over[0]",
                              "cn_alpha": 5.36588,
                              "cp": 267.66,
                              "arm": 92.6597,
                              "corrective_moment": 0.0309979,
                              "damping_moment": 0.000191484
                            }
                          ],
                          "pitch_inertia": 0.0004,
                          "natural_frequency_rad_s": 19.1908,
                          "natural_frequency_hz": 3.0543,
                          "damping_ratio": 0.0789335,
                          "wavelength_of_yaw": 4911.1,
                          "note": "single-plane analysis (pitch rotation about the CG only): it underestimates the damping, because the vehicle is also free to move laterally, which raises the natural frequency and the damping (paper section 4, its Ref. 8)"
                        }
                      },
                      "warnings": [
                        {
                          "code": "BODY_LENGTH_OUT_OF_RANGE",
                          "severity": "warning",
                          "message": "cylinder length / d = 9.58333 is outside the range of ESDU 89008 (10 to 20, paper section 8)",
                          "pointer": "/vehicle/body",
                          "source": "ESDU 89008"
                        },
                        {
                          "code": "FINS_FRONTAL_AREA",
                          "severity": "warning",
                          "message": "the fins' edges present 80 % of the body's frontal area, over 50 %: their pressure and base drag dominate the build-up (give thinner fins, or rounded or airfoil sections)",
                          "pointer": "/vehicle/fin_sets"
                        },
                        {
                          "code": "DRAG_ABOVE_GENERIC",
                          "severity": "warning",
                          "message": "at Mach 0.5 the build-up's CD is 1.7 times the paper's generic curve (paper section 6): its largest term is the skin-friction drag, 56 % of the total (drag.components)",
                          "pointer": "/vehicle",
                          "source": "paper section 6",
                          "mach": 0.5
                        },
                        {
                          "code": "GUST_ANGLE_HIGH",
                          "severity": "warning",
                          "message": "a gust of 3 m/s at the rail-exit speed of 15 m/s gives an angle of attack of 11.3 deg (equ. 3.2), over 5 deg: Barrowman's small-angle assumption fails and the launcher is too short; the rail-exit speed must be at least 34.3 m/s",
                          "pointer": "/launch/rail_exit_speed",
                          "source": "equ. 3.2",
                          "alpha_deg": 11.3099
                        },
                        {
                          "code": "GUST_ANGLE_OUTSIDE_SWEEP",
                          "severity": "warning",
                          "message": "the gust angle at rail exit is 11.3 deg but the angle-of-attack sweep stops at 10 deg: the margin at the gust angle is not known (extend conditions.alpha_deg)",
                          "pointer": "/conditions/alpha_deg",
                          "alpha_deg": 11.3099
                        }
                      ]
                    }
            'text/csv; charset=utf-8':
              schema:
                type: string
              examples:
                drag:
                  summary: '?table=drag for tests/data/alpha3.json: a drag curve for RocketPy'
                  value: |
                    0.1,0.798038
                    0.2,0.803721
                    0.3,0.814179
                    0.4,0.83116
                    0.5,0.857812
        '400':
          $ref: '#/components/responses/BadRequest'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/OutOfMemory'
    options:
      operationId: analyzePreflight
      tags: [cors]
      summary: CORS preflight for /v1/analyze
      responses:
        '204':
          $ref: '#/components/responses/PreflightPost'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /v1/validate:
    post:
      operationId: validate
      tags: [analysis]
      summary: Validate a vehicle
      description: |
        Reads and checks the request exactly as POST /v1/analyze does, and
        replies with the derived geometry and the notes that do not depend on
        Mach or angle, without running the methods. Invalid requests get the
        same 400 errors as /v1/analyze.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: ../schemas/request.json
            examples:
              alpha3:
                summary: A small three-fin model rocket (tests/data/alpha3.json)
                value:
                  {
                    "vehicle": {
                      "name": "Small three-fin model rocket",
                      "units": "mm",
                      "nose": {"shape": "tangent_ogive", "length": 70, "diameter": 24},
                      "body": [{"type": "tube", "length": 230, "diameter": 24}],
                      "fin_sets": [
                        {
                          "count": 3,
                          "root_chord": 50,
                          "tip_chord": 30,
                          "span": 50,
                          "sweep_length": 20,
                          "thickness": 2.4,
                          "position": 250,
                          "cross_section": "rounded"
                        }
                      ],
                      "mass": {"cg": 175, "cg_burnout": 165, "mass": 0.045, "pitch_inertia": 0.0004},
                      "surface": {"finish": "paint"}
                    },
                    "conditions": {
                      "mach": {"from": 0.1, "to": 0.5, "step": 0.1},
                      "alpha_deg": [0, 2, 4, 6, 8, 10],
                      "altitude": 0,
                      "power": "off"
                    },
                    "launch": {"wind_speed": 3.0, "rail_exit_speed": 15.0}
                  }
      responses:
        '200':
          description: The request is valid; its geometry.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
            Vary:
              $ref: '#/components/headers/Vary'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
          content:
            application/json:
              schema:
                $ref: ../schemas/validate-response.json
              examples:
                alpha3:
                  summary: The reply for tests/data/alpha3.json
                  value:
                    {
                      "valid": true,
                      "units": "mm",
                      "vehicle": {
                        "name": "Small three-fin model rocket",
                        "length": 300,
                        "reference_diameter": 24,
                        "reference_area": 452.389,
                        "max_diameter": 24,
                        "length_calibers": 12.5,
                        "nose": {
                          "shape": "tangent_ogive",
                          "length": 70,
                          "diameter": 24,
                          "fineness": 2.91667,
                          "volume": 17030.3,
                          "planform_area": 1126.56,
                          "planform_centroid": 43.6471
                        },
                        "body": [
                          {
                            "type": "tube",
                            "x_fore": 70,
                            "x_aft": 300,
                            "fore_diameter": 24,
                            "aft_diameter": 24,
                            "volume": 104050,
                            "planform_area": 5520,
                            "planform_centroid": 115
                          }
                        ],
                        "fin_sets": [
                          {
                            "planform_area": 2000,
                            "mid_chord_length": 50.9902,
                            "sweep_length": 20,
                            "le_sweep_deg": 21.8014,
                            "mid_chord_sweep_deg": 11.3099,
                            "aspect_ratio": 2.5,
                            "taper_ratio": 0.6,
                            "mac_length": 40.8333,
                            "mac_x": 259.167,
                            "mac_y": 22.9167,
                            "body_radius": 12
                          }
                        ]
                      },
                      "warnings": [
                        {
                          "code": "FIN_MODEL_GENERAL",
                          "severity": "info",
                          "message": "fin set 0 (aspect ratio 2.5, taper 0.6) is not the Aspire planform (2.029, 0.327): the general fin model is used",
                          "pointer": "/vehicle/fin_sets/0"
                        },
                        {
                          "code": "BODY_LENGTH_OUT_OF_RANGE",
                          "severity": "warning",
                          "message": "cylinder length / d = 9.58333 is outside the range of ESDU 89008 (10 to 20, paper section 8)",
                          "pointer": "/vehicle/body",
                          "source": "ESDU 89008"
                        },
                        {
                          "code": "VISCOUS_TERMS_TURBULENT",
                          "severity": "info",
                          "message": "the viscous corrections (equ. 5.2, 5.3) assume a fully turbulent boundary layer: reasonable for supersonic flight and HPR vehicles, not for small model rockets",
                          "pointer": "/vehicle",
                          "source": "ESDU 89008"
                        }
                      ]
                    }
        '400':
          $ref: '#/components/responses/BadRequest'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/OutOfMemory'
    options:
      operationId: validatePreflight
      tags: [cors]
      summary: CORS preflight for /v1/validate
      responses:
        '204':
          $ref: '#/components/responses/PreflightPost'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /v1/import:
    post:
      operationId: importDesign
      tags: [analysis]
      summary: The request of an OpenRocket or RockSim design file
      description: |
        Reads an OpenRocket `.ork` file (a ZIP holding `rocket.ork`, the
        gzip'ed XML of older versions, or the plain XML) or a RockSim `.rkt`
        file (XML), recognised by content, and replies with the aerod request
        for it: the external body, fin sets and fittings, the mass properties
        from every component's material, the file's overrides and, when the
        motors' files were given to `aerod import --motor`, the motors (over
        HTTP there is no motor file: a design that loads a motor gets its
        empty CG and `IMPORT_MOTOR_UNKNOWN`). The `import` object records the
        source, the configuration and stages used, the masses and every
        approximation (docs/import.md). Post the reply to /v1/analyze or
        /v1/check as it is. The body may be up to `--max-import-body`
        (default 8 MiB); an archive that unpacks past 64 MiB gets 413.
      parameters:
        - name: config
          in: query
          required: false
          description: The motor configuration by name or id (default the design's default).
          schema:
            type: string
        - name: stage
          in: query
          required: false
          description: The stack from the top stage (0) down to this stage (default all stages).
          schema:
            type: integer
            minimum: 0
            maximum: 64
      requestBody:
        required: true
        content:
          application/zip:
            schema:
              type: string
              format: binary
          application/gzip:
            schema:
              type: string
              format: binary
          application/xml:
            schema:
              type: string
              format: binary
      responses:
        '200':
          description: The request JSON for the design, with its `import` record.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
            Vary:
              $ref: '#/components/headers/Vary'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
          content:
            application/json:
              schema:
                $ref: ../schemas/request.json
        '400':
          description: Not a design file, a corrupt archive or ill-formed XML, a DTD, a component aerod cannot represent (`invalid_design`, the message naming the component by its path in the design tree), or a `stage` that is not a number (`out_of_range`).
          content:
            application/json:
              schema:
                $ref: ../schemas/error.json
              examples:
                unknownComponent:
                  summary: A component type OpenRocket does not have
                  value:
                    {
                      "error": {
                        "code": "invalid_design",
                        "message": "Sustainer/Body tube/warpdrive: unknown component type <warpdrive>",
                        "pointer": ""
                      },
                      "errors": [
                        {
                          "code": "invalid_design",
                          "message": "Sustainer/Body tube/warpdrive: unknown component type <warpdrive>",
                          "pointer": ""
                        }
                      ]
                    }
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          description: The body is larger than `--max-import-body`, or the design unpacks past 64 MiB.
          content:
            application/json:
              schema:
                $ref: ../schemas/error.json
        '415':
          description: The Content-Type is not application/zip, application/gzip, application/xml (or text/xml).
          content:
            application/json:
              schema:
                $ref: ../schemas/error.json
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/OutOfMemory'
    options:
      operationId: importPreflight
      tags: [cors]
      summary: CORS preflight for /v1/import
      responses:
        '204':
          $ref: '#/components/responses/PreflightPost'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /v1/check:
    post:
      operationId: check
      tags: [analysis]
      summary: The stability verdict of a vehicle
      description: |
        Runs every method on the request and applies the stability verdict
        rules (docs/warnings.md): static margins over the Mach envelope from
        both methods and against angle of attack at every CG given, the
        paper's suggested margins for the flight profile, the gust angle at
        rail exit, damping. The reply is the verdict document `aerod check
        --format json` gives for each file. Invalid requests get the same 400
        errors as /v1/analyze.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: ../schemas/request.json
            examples:
              hybrid_burn:
                summary: A hybrid whose CG moves aft over the burn (tests/data/hybrid_burn.json)
                value:
                  {
                    "vehicle": {
                      "name": "Hybrid, windy day: CG moves aft over the burn, still 2 calibres",
                      "units": "mm",
                      "nose": {
                        "shape": "tangent_ogive",
                        "length": 270,
                        "diameter": 54
                      },
                      "body": [
                        {
                          "type": "tube",
                          "length": 700,
                          "diameter": 54
                        }
                      ],
                      "fin_sets": [
                        {
                          "count": 4,
                          "root_chord": 120,
                          "tip_chord": 50,
                          "span": 60,
                          "sweep_length": 60,
                          "thickness": 3,
                          "position": 850,
                          "cross_section": "rounded"
                        }
                      ],
                      "mass": {
                        "cg": 640,
                        "mass": 1.6,
                        "pitch_inertia": 0.19
                      }
                    },
                    "conditions": {
                      "mach": {
                        "from": 0.1,
                        "to": 0.7,
                        "step": 0.1
                      },
                      "alpha_deg": [
                        0,
                        2,
                        4,
                        6,
                        8,
                        10
                      ],
                      "altitude": 300
                    },
                    "launch": {
                      "wind_speed": 5.0,
                      "gust_speed": 6.0,
                      "rail_exit_speed": 75.0
                    },
                    "flight": {
                      "profile": "windy",
                      "stage": 1,
                      "peak_mach": 0.7,
                      "peak_altitude": 1500,
                      "cg_positions": [
                        640,
                        650,
                        660
                      ]
                    }
                  }
      responses:
        '200':
          description: The verdict (pass, warn or fail) with every reason.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
            Vary:
              $ref: '#/components/headers/Vary'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
          content:
            application/json:
              schema:
                $ref: ../schemas/check-response.json
              examples:
                hybrid_burn:
                  summary: The reply for tests/data/hybrid_burn.json
                  value:
                    {
                      "verdict": "pass",
                      "units": "mm",
                      "vehicle": {
                        "name": "Hybrid, windy day: CG moves aft over the burn, still 2 calibres",
                        "length": 970,
                        "reference_diameter": 54,
                        "length_calibers": 17.963
                      },
                      "stability": {
                        "verdict": "pass",
                        "min_static_margin_calibers": 2.28767,
                        "min_static_margin_percent": 12.7355,
                        "at_mach": 0,
                        "method": "barrowman",
                        "at_cg": "cg_positions[2]",
                        "cg": 660,
                        "worst_case_margin_calibers": 1.77327,
                        "worst_case_at_mach": 0,
                        "worst_case_method": "barrowman",
                        "band_calibers": 0.5144,
                        "verdict_margin": "worst_case",
                        "reasons": [],
                        "thresholds": {
                          "min_margin_calibers": 1,
                          "recommended_margin_calibers": 1.5,
                          "weathercock_calibers": 3,
                          "slender_calibers": 20,
                          "gust_limit_deg": 5,
                          "windy_wind_speed": 3.4,
                          "jetstream_altitude": 9000,
                          "transonic_mach": [
                            0.8,
                            1.2
                          ],
                          "transonic_loss_warning_calibers": 0.5,
                          "fin_aspect_ratio": [
                            1,
                            4
                          ],
                          "fin_thickness_ratio": 0.1,
                          "boattail_separation_deg": 10
                        },
                        "recommendation": {
                          "stage": 1,
                          "declared_profile": "windy",
                          "profiles": [
                            {
                              "profile": "calm",
                              "from": "baseline",
                              "suggested_margin_calibers": [
                                1,
                                1.5
                              ]
                            },
                            {
                              "profile": "windy",
                              "from": "flight.profile",
                              "suggested_margin_calibers": [
                                1.5,
                                2
                              ]
                            }
                          ],
                          "governing_profile": "windy",
                          "table_margin_calibers": [
                            1.5,
                            2
                          ],
                          "length_calibers": 17.963,
                          "slender": false,
                          "slender_addition_calibers": 0,
                          "recommended_margin_calibers": 1.5,
                          "suggested_range_calibers": [
                            1.5,
                            2
                          ],
                          "overridden": false
                        },
                        "envelope": {
                          "peak_mach": 0.7,
                          "mach_points": 7,
                          "max_mach_analysed": 0.7
                        },
                        "margins": [
                          {
                            "source": "cg",
                            "pointer": "/vehicle/mass/cg",
                            "cg": 640,
                            "barrowman_calibers": 2.65804,
                            "barrowman_percent": 14.7973,
                            "extended_calibers": [
                              2.86841,
                              2.89498,
                              2.91194,
                              2.92381,
                              2.93679,
                              2.94442,
                              2.96276
                            ],
                            "extended_percent": [
                              15.9685,
                              16.1164,
                              16.2108,
                              16.2769,
                              16.3491,
                              16.3916,
                              16.4937
                            ],
                            "extended_min_calibers": 2.86841,
                            "extended_min_at_mach": 0.1,
                            "extended_max_calibers": 2.96276,
                            "extended_max_at_mach": 0.7,
                            "min_calibers": 2.65804,
                            "min_percent": 14.7973,
                            "min_at_mach": 0,
                            "min_method": "barrowman",
                            "alpha": {
                              "mach": 0.3,
                              "static_margin_calibers": [
                                2.65063,
                                2.65841,
                                2.69963,
                                2.70594,
                                2.70513,
                                2.71185
                              ],
                              "min_calibers": 2.65063,
                              "min_at_alpha_deg": 0
                            },
                            "gust_margin_calibers": 2.70144
                          },
                          {
                            "source": "cg_positions[0]",
                            "pointer": "/flight/cg_positions/0",
                            "cg": 640,
                            "barrowman_calibers": 2.65804,
                            "barrowman_percent": 14.7973,
                            "extended_calibers": [
                              2.86841,
                              2.89498,
                              2.91194,
                              2.92381,
                              2.93679,
                              2.94442,
                              2.96276
                            ],
                            "extended_percent": [
                              15.9685,
                              16.1164,
                              16.2108,
                              16.2769,
                              16.3491,
                              16.3916,
                              16.4937
                            ],
                            "extended_min_calibers": 2.86841,
                            "extended_min_at_mach": 0.1,
                            "extended_max_calibers": 2.96276,
                            "extended_max_at_mach": 0.7,
                            "min_calibers": 2.65804,
                            "min_percent": 14.7973,
                            "min_at_mach": 0,
                            "min_method": "barrowman",
                            "alpha": {
                              "mach": 0.3,
                              "static_margin_calibers": [
                                2.65063,
                                2.65841,
                                2.69963,
                                2.70594,
                                2.70513,
                                2.71185
                              ],
                              "min_calibers": 2.65063,
                              "min_at_alpha_deg": 0
                            },
                            "gust_margin_calibers": 2.70144
                          },
                          {
                            "source": "cg_positions[1]",
                            "pointer": "/flight/cg_positions/1",
                            "cg": 650,
                            "barrowman_calibers": 2.47285,
                            "barrowman_percent": 13.7664,
                            "extended_calibers": [
                              2.68322,
                              2.7098,
                              2.72676,
                              2.73862,
                              2.7516,
                              2.75923,
                              2.77757
                            ],
                            "extended_percent": [
                              14.9375,
                              15.0855,
                              15.1799,
                              15.2459,
                              15.3182,
                              15.3607,
                              15.4628
                            ],
                            "extended_min_calibers": 2.68322,
                            "extended_min_at_mach": 0.1,
                            "extended_max_calibers": 2.77757,
                            "extended_max_at_mach": 0.7,
                            "min_calibers": 2.47285,
                            "min_percent": 13.7664,
                            "min_at_mach": 0,
                            "min_method": "barrowman",
                            "alpha": {
                              "mach": 0.3,
                              "static_margin_calibers": [
                                2.46544,
                                2.47323,
                                2.51445,
                                2.52075,
                                2.51994,
                                2.52667
                              ],
                              "min_calibers": 2.46544,
                              "min_at_alpha_deg": 0
                            },
                            "gust_margin_calibers": 2.51626
                          },
                          {
                            "source": "cg_positions[2]",
                            "pointer": "/flight/cg_positions/2",
                            "cg": 660,
                            "barrowman_calibers": 2.28767,
                            "barrowman_percent": 12.7355,
                            "extended_calibers": [
                              2.49804,
                              2.52461,
                              2.54157,
                              2.55344,
                              2.56641,
                              2.57405,
                              2.59239
                            ],
                            "extended_percent": [
                              13.9066,
                              14.0545,
                              14.149,
                              14.215,
                              14.2873,
                              14.3298,
                              14.4319
                            ],
                            "extended_min_calibers": 2.49804,
                            "extended_min_at_mach": 0.1,
                            "extended_max_calibers": 2.59239,
                            "extended_max_at_mach": 0.7,
                            "min_calibers": 2.28767,
                            "min_percent": 12.7355,
                            "min_at_mach": 0,
                            "min_method": "barrowman",
                            "alpha": {
                              "mach": 0.3,
                              "static_margin_calibers": [
                                2.28026,
                                2.28804,
                                2.32926,
                                2.33557,
                                2.33476,
                                2.34148
                              ],
                              "min_calibers": 2.28026,
                              "min_at_alpha_deg": 0
                            },
                            "gust_margin_calibers": 2.33107
                          }
                        ],
                        "uncertainty": {
                          "propagation": "linear",
                          "step_calibers": 0.001,
                          "combination": "root_sum_square",
                          "points": {
                            "method": [
                              "barrowman",
                              "extended",
                              "extended",
                              "extended",
                              "extended",
                              "extended",
                              "extended",
                              "extended"
                            ],
                            "mach": [
                              0,
                              0.1,
                              0.2,
                              0.3,
                              0.4,
                              0.5,
                              0.6,
                              0.7
                            ],
                            "cp": [
                              783.534,
                              794.894,
                              796.329,
                              797.245,
                              797.886,
                              798.586,
                              798.999,
                              799.989
                            ],
                            "margin_calibers": [
                              2.28767,
                              2.49804,
                              2.52461,
                              2.54157,
                              2.55344,
                              2.56641,
                              2.57405,
                              2.59239
                            ],
                            "worst_case_calibers": [
                              1.77327,
                              1.98134,
                              2.01001,
                              2.02697,
                              2.03884,
                              2.05181,
                              2.05945,
                              2.07779
                            ],
                            "band_calibers": [
                              0.5144,
                              0.516692,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146
                            ],
                            "method_band_calibers": [
                              0.5144,
                              0.516692,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146,
                              0.5146
                            ],
                            "method_band_source": [
                              "validation",
                              "paper_section_8",
                              "validation",
                              "validation",
                              "validation",
                              "validation",
                              "validation",
                              "validation"
                            ],
                            "input_band_calibers": [
                              0,
                              0,
                              0,
                              0,
                              0,
                              0,
                              0,
                              0
                            ]
                          },
                          "sensitivities": {
                            "cg": [
                              -0.0185185,
                              -0.0185185,
                              -0.0185185,
                              -0.0185185,
                              -0.0185185,
                              -0.0185185,
                              -0.0185185,
                              -0.0185185
                            ],
                            "fin_span": [
                              0.0501199,
                              0.0402101,
                              0.0399192,
                              0.0398218,
                              0.0398848,
                              0.0400007,
                              0.0403026,
                              0.0405118
                            ],
                            "root_chord": [
                              0.00514731,
                              0.00583543,
                              0.00575427,
                              0.00563309,
                              0.00546685,
                              0.00524678,
                              0.00496593,
                              0.00460743
                            ],
                            "fin_position": [
                              0.0157666,
                              0.0157445,
                              0.0158153,
                              0.0158553,
                              0.0158841,
                              0.015911,
                              0.0159295,
                              0.0159613
                            ],
                            "nose_length": [
                              -0.00146954,
                              -0.00163096,
                              -0.00158322,
                              -0.0015516,
                              -0.00152889,
                              -0.00151517,
                              -0.00150087,
                              -0.00148001
                            ]
                          },
                          "changes": [
                            {
                              "input": "cg",
                              "change": 0,
                              "threshold_calibers": 1.5
                            },
                            {
                              "input": "fin_span",
                              "change": 0,
                              "threshold_calibers": 1.5
                            },
                            {
                              "input": "root_chord",
                              "change": 0,
                              "threshold_calibers": 1.5
                            },
                            {
                              "input": "fin_position",
                              "change": 0,
                              "threshold_calibers": 1.5
                            },
                            {
                              "input": "nose_length",
                              "change": 0,
                              "threshold_calibers": 1.5
                            }
                          ]
                        },
                        "gust": {
                          "wind_speed": 5,
                          "gust_speed": 6,
                          "limit_deg": 5,
                          "min_rail_exit_speed": 68.5803,
                          "rail_exit_speed": 75,
                          "angle_deg": 4.57392,
                          "over_limit": false,
                          "margin_calibers": 2.33107,
                          "margin_cg": "cg_positions[2]"
                        },
                        "damping": {
                          "speed": 75,
                          "speed_source": "launch.rail_exit_speed",
                          "guarded_speed": 75,
                          "mach": 0.221147,
                          "density": 1.19011,
                          "cg": 640,
                          "cn_alpha": 17.6598,
                          "cm_alpha": -51.1913,
                          "dynamic_pressure": 3347.17,
                          "corrective_moment_coefficient": 21.1907,
                          "damping_moment_coefficient": 0.157776,
                          "terms": [
                            {
                              "name": "forebody",
                              "cn_alpha": 2.00737,
                              "cp": 125.82,
                              "arm": -514.18,
                              "corrective_moment": -7.91223,
                              "damping_moment": 0.0542441
                            },
                            {
                              "name": "crossflow",
                              "cn_alpha": 0,
                              "cp": 527.525,
                              "arm": -112.475,
                              "corrective_moment": 0,
                              "damping_moment": 0
                            },
                            {
                              "name": "viscous_displacement",
                              "cn_alpha": 0.323387,
                              "cp": 485,
                              "arm": -155,
                              "corrective_moment": -0.384246,
                              "damping_moment": 0.000794109
                            },
                            {
                              "name": "viscous_friction",
                              "cn_alpha": 0.238211,
                              "cp": 485,
                              "arm": -155,
                              "corrective_moment": -0.283041,
                              "damping_moment": 0.000584952
                            },
                            {
                              "name": "fin_sets[0]",
                              "cn_alpha": 11.0715,
                              "cp": 898.333,
                              "arm": 258.333,
                              "corrective_moment": 21.9251,
                              "damping_moment": 0.0755198
                            },
                            {
                              "name": "carry_over[0]",
                              "cn_alpha": 4.01934,
                              "cp": 894.618,
                              "arm": 254.618,
                              "corrective_moment": 7.84513,
                              "damping_moment": 0.0266335
                            }
                          ],
                          "pitch_inertia": 0.19,
                          "natural_frequency_rad_s": 10.5608,
                          "natural_frequency_hz": 1.6808,
                          "damping_ratio": 0.0393154,
                          "wavelength_of_yaw": 44621.6,
                          "note": "single-plane analysis (pitch rotation about the CG only): it underestimates the damping, because the vehicle is also free to move laterally, which raises the natural frequency and the damping (paper section 4, its Ref. 8)"
                        }
                      },
                      "warnings": [
                        {
                          "code": "FIN_MODEL_GENERAL",
                          "severity": "info",
                          "message": "fin set 0 (aspect ratio 1.41, taper 0.417) is not the Aspire planform (2.029, 0.327): the general fin model is used",
                          "pointer": "/vehicle/fin_sets/0"
                        },
                        {
                          "code": "VISCOUS_TERMS_TURBULENT",
                          "severity": "info",
                          "message": "the viscous corrections (equ. 5.2, 5.3) assume a fully turbulent boundary layer: reasonable for supersonic flight and HPR vehicles, not for small model rockets",
                          "pointer": "/vehicle",
                          "source": "ESDU 89008"
                        },
                        {
                          "code": "CG_MOVES_AFT",
                          "severity": "info",
                          "message": "the CG moves aft by 20 mm over the burn, to the CG at 660 mm (flight.cg_positions[2]): the static margin falls from 2.66 calibres at launch to 2.29 by the Barrowman method",
                          "pointer": "/flight/cg_positions/2"
                        },
                        {
                          "code": "DAMPING_SINGLE_PLANE",
                          "severity": "info",
                          "message": "damping ratio 0.0393, natural frequency 1.68 Hz at 75 m/s: this single-plane analysis (pitch rotation only) underestimates the damping, because the vehicle is also free to move laterally, which raises the frequency and the damping (paper section 4, its Ref. 8)",
                          "pointer": "/vehicle/mass/pitch_inertia",
                          "mach": 0.221147
                        }
                      ]
                    }
        '400':
          $ref: '#/components/responses/BadRequest'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/OutOfMemory'
    options:
      operationId: checkPreflight
      tags: [cors]
      summary: CORS preflight for /v1/check
      responses:
        '204':
          $ref: '#/components/responses/PreflightPost'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /v1/render:
    post:
      operationId: render
      tags: [analysis]
      summary: Pictures of the analysis, as SVG
      description: |
        Runs the analysis of /v1/analyze on the request and draws it: the side
        view to scale (the body outline, a fin of each set above and below, a
        scale bar, the CG at launch and at burnout, Barrowman's CP and the
        extended method's at the sweep's lowest Mach, the static margins in a
        caption) and the plots (CN_alpha, CP, static margin and total CD
        against Mach; CN and CP against angle of attack), the same drawings
        the web page shows, for CI jobs to attach to a pull request. The side
        view is 960 user units wide, the nose tip at x = 40 and the tail at
        x = 920; every mark and plot point carries its numbers in data-*
        attributes (docs/render.md). The body is a JSON request as for
        /v1/analyze, with the same 400 errors. `aerod render FILE --out DIR`
        writes the same images as DIR/NAME.svg.
      parameters:
        - name: image
          in: query
          required: false
          description: One image alone, as `image/svg+xml`; without it, every image in a JSON object. A name the request has no image of (`margin` without vehicle.mass.cg, `alpha_cn` or `alpha_cp` without an angle sweep) or no image at all gets 400 `invalid_value`.
          schema:
            type: string
            enum: [side_view, cn_alpha, cp, margin, cd, alpha_cn, alpha_cp]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: ../schemas/request.json
      responses:
        '200':
          description: The images, or with `image` the one image.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
            Vary:
              $ref: '#/components/headers/Vary'
            Access-Control-Allow-Origin:
              $ref: '#/components/headers/Access-Control-Allow-Origin'
          content:
            application/json:
              schema:
                $ref: ../schemas/render-response.json
            image/svg+xml:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/BadRequest'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '500':
          $ref: '#/components/responses/InternalError'
        '503':
          $ref: '#/components/responses/OutOfMemory'
    options:
      operationId: renderPreflight
      tags: [cors]
      summary: CORS preflight for /v1/render
      responses:
        '204':
          $ref: '#/components/responses/PreflightPost'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /healthz:
    get:
      operationId: health
      tags: [operations]
      summary: Liveness
      description: 200 while the daemon answers requests, draining included (readiness is /readyz).
      responses:
        '200':
          description: The daemon is up.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
          content:
            application/json:
              schema:
                $ref: ../schemas/health.json
              examples:
                ok:
                  summary: Up
                  value: {"status": "ok"}
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '405':
          $ref: '#/components/responses/MethodNotAllowedGet'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    head:
      operationId: healthHead
      tags: [operations]
      summary: Liveness, headers only
      responses:
        '200':
          $ref: '#/components/responses/HeadOk'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    options:
      operationId: healthPreflight
      tags: [cors]
      summary: CORS preflight for /healthz
      responses:
        '204':
          $ref: '#/components/responses/PreflightGet'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /readyz:
    get:
      operationId: ready
      tags: [operations]
      summary: Readiness
      description: |
        200 while the daemon accepts connections; 503 `draining` from the
        SIGTERM that begins its drain (it then finishes the requests in
        flight and takes no new connection, so a new probe is refused: either
        way the replica is out of rotation). A load balancer or Kubernetes'
        readiness probe stops routing to it; `/healthz` stays the liveness
        check.
      responses:
        '200':
          description: Accepting.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
          content:
            application/json:
              schema:
                $ref: ../schemas/ready.json
              examples:
                ready:
                  summary: Accepting
                  value: {"status": "ready"}
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '405':
          $ref: '#/components/responses/MethodNotAllowedGet'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '503':
          description: Draining after SIGTERM (on a connection opened before it).
          content:
            application/json:
              schema:
                $ref: ../schemas/error.json
              examples:
                draining:
                  summary: After SIGTERM
                  value:
                    {
                      "error": {
                        "code": "draining",
                        "message": "the daemon is draining after SIGTERM: it finishes what is in flight and takes nothing new",
                        "pointer": ""
                      },
                      "errors": [
                        {
                          "code": "draining",
                          "message": "the daemon is draining after SIGTERM: it finishes what is in flight and takes nothing new",
                          "pointer": ""
                        }
                      ]
                    }
    head:
      operationId: readyHead
      tags: [operations]
      summary: Readiness, headers only
      responses:
        '200':
          $ref: '#/components/responses/HeadOk'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '503':
          description: Draining after SIGTERM, headers only.
    options:
      operationId: readyPreflight
      tags: [cors]
      summary: CORS preflight for /readyz
      responses:
        '204':
          $ref: '#/components/responses/PreflightGet'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /metrics:
    get:
      operationId: metrics
      tags: [operations]
      summary: Prometheus metrics
      description: |
        The daemon's counters in the Prometheus text exposition format
        0.0.4, since it started: `aerod_http_requests_total{route,status}`
        (route is the path of an API or operations route, `static` for the
        page, its files and this contract, `unmatched` for a 404 no route
        serves), `aerod_http_requests_unanswered_total`, the histograms
        `aerod_http_request_duration_seconds{route}` (headers in to reply
        sent) and `aerod_analysis_duration_seconds{route}` (the API call
        alone), `aerod_http_request_body_bytes_total`,
        `aerod_http_response_body_bytes_total`,
        `aerod_http_requests_in_flight`, `aerod_connections_open`,
        `aerod_connections_refused_total` (over `--connection-limit` or
        `--per-ip-limit`), `aerod_connections_closed_total{reason}`
        (`header_deadline`, `body_deadline`, `shed`) and `aerod_ready`. A
        request is counted once it completes, so a scrape does not count
        itself. Each replica has its own counters: scrape each one.
      responses:
        '200':
          description: The exposition.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
          content:
            'text/plain; version=0.0.4; charset=utf-8':
              schema:
                type: string
              examples:
                start:
                  summary: Part of the exposition after one analysis
                  value: |
                    # HELP aerod_http_requests_total Requests answered, by route ("static": the page, its files and the contract; "unmatched": no route) and status.
                    # TYPE aerod_http_requests_total counter
                    aerod_http_requests_total{route="/v1/analyze",status="200"} 1
                    # HELP aerod_http_requests_in_flight Requests whose headers are in and whose reply is not complete (this one included).
                    # TYPE aerod_http_requests_in_flight gauge
                    aerod_http_requests_in_flight 1
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '405':
          $ref: '#/components/responses/MethodNotAllowedGet'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    head:
      operationId: metricsHead
      tags: [operations]
      summary: Metrics, headers only
      responses:
        '200':
          $ref: '#/components/responses/HeadOk'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    options:
      operationId: metricsPreflight
      tags: [cors]
      summary: CORS preflight for /metrics
      responses:
        '204':
          $ref: '#/components/responses/PreflightGet'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /v1/version:
    get:
      operationId: version
      tags: [operations]
      summary: Version and methods
      description: The release, the build's source revision and which result blocks the analysis carries.
      responses:
        '200':
          description: What is running.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
          content:
            application/json:
              schema:
                $ref: ../schemas/version.json
              examples:
                current:
                  summary: This build
                  value: {"name": "aerod", "version": "0.1.0", "build": "v0.1.0", "methods": {"barrowman": true, "extended": true, "drag": true, "stability": true}}
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '405':
          $ref: '#/components/responses/MethodNotAllowedGet'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    head:
      operationId: versionHead
      tags: [operations]
      summary: Version, headers only
      responses:
        '200':
          $ref: '#/components/responses/HeadOk'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    options:
      operationId: versionPreflight
      tags: [cors]
      summary: CORS preflight for /v1/version
      responses:
        '204':
          $ref: '#/components/responses/PreflightGet'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /:
    get:
      operationId: calculatorPage
      tags: [page]
      summary: The calculator page
      description: |
        A single-page calculator built on this API (docs/web.md). Its files
        are served beside it by exact name: `/app.js`, `/form.js`,
        `/results.js`, `/schema.js`, `/pointer.js`, `/app.css`,
        `/example.json`, `/favicon.svg`, each with its media type, an ETag
        and the same headers. Every reply of the daemon carries the
        Content-Security-Policy below.
      parameters:
        - name: If-None-Match
          in: header
          required: false
          description: An ETag the client holds; when it is the page's (weak comparison, lists, `*`), the reply is 304.
          schema:
            type: string
      responses:
        '200':
          description: The page.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control'
            Content-Security-Policy:
              $ref: '#/components/headers/Content-Security-Policy'
          content:
            'text/html; charset=utf-8':
              schema:
                type: string
              examples:
                start:
                  summary: Its first line
                  value: "<!doctype html>\n"
        '304':
          description: "Not modified: the client's copy is current."
          headers:
            ETag:
              $ref: '#/components/headers/ETag'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '405':
          $ref: '#/components/responses/MethodNotAllowedGet'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    head:
      operationId: calculatorPageHead
      tags: [page]
      summary: The calculator page, headers only
      responses:
        '200':
          $ref: '#/components/responses/HeadOk'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /openapi.yaml:
    get:
      operationId: openapiDocument
      tags: [contract]
      summary: This document
      description: The OpenAPI document, byte for byte as built into the daemon.
      responses:
        '200':
          description: The OpenAPI 3.1 document.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
          content:
            application/yaml:
              schema:
                type: string
              examples:
                start:
                  summary: Its first line
                  value: "openapi: 3.1.0\n"
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '405':
          $ref: '#/components/responses/MethodNotAllowedGet'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    head:
      operationId: openapiDocumentHead
      tags: [contract]
      summary: This document, headers only
      responses:
        '200':
          $ref: '#/components/responses/HeadOk'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    options:
      operationId: openapiDocumentPreflight
      tags: [cors]
      summary: CORS preflight for /openapi.yaml
      responses:
        '204':
          $ref: '#/components/responses/PreflightGet'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
  /v1/schemas/{name}:
    parameters:
      - name: name
        in: path
        required: true
        description: The schema's file name in schemas/, without `.json`.
        schema:
          type: string
          enum: [analyze-response, check-report, check-response, error, geometry, health, import, ready, render-response, request, stability, validate-response, vehicle, version, warning]
        example: health
    get:
      operationId: schema
      tags: [contract]
      summary: A JSON Schema
      description: The JSON Schema (2020-12) schemas/{name}.json, byte for byte as built into the daemon. Its `$ref`s name the other schemas by their `$id`, https://aerod.example/schemas/NAME.json, which is /v1/schemas/NAME here.
      responses:
        '200':
          description: The schema document.
          headers:
            X-Content-Type-Options:
              $ref: '#/components/headers/X-Content-Type-Options'
          content:
            application/json:
              schema:
                description: A JSON Schema 2020-12 document.
                type: object
                required: [$schema, $id, title]
                properties:
                  $schema:
                    const: https://json-schema.org/draft/2020-12/schema
                  $id:
                    type: string
                    pattern: '^https://aerod\.example/schemas/[a-z-]+\.json$'
                  title:
                    type: string
              examples:
                health:
                  summary: schemas/health.json
                  value:
                    {
                      "$schema": "https://json-schema.org/draft/2020-12/schema",
                      "$id": "https://aerod.example/schemas/health.json",
                      "title": "Health",
                      "description": "The reply of GET /healthz: the daemon is up and answering.",
                      "type": "object",
                      "additionalProperties": false,
                      "required": ["status"],
                      "properties": {
                        "status": {"description": "Always \"ok\" when the daemon answers.", "const": "ok"}
                      }
                    }
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowedGet'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    head:
      operationId: schemaHead
      tags: [contract]
      summary: A JSON Schema, headers only
      responses:
        '200':
          $ref: '#/components/responses/HeadOk'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '404':
          $ref: '#/components/responses/NotFoundHead'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
    options:
      operationId: schemaPreflight
      tags: [cors]
      summary: CORS preflight for /v1/schemas/{name}
      responses:
        '204':
          $ref: '#/components/responses/PreflightGet'
        '400':
          $ref: '#/components/responses/BadTransferEncoding'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
components:
  headers:
    X-Content-Type-Options:
      description: Always `nosniff`.
      schema:
        type: string
        const: nosniff
    ETag:
      description: A strong validator of an embedded file (the start of its SHA-256), for If-None-Match.
      schema:
        type: string
        pattern: '^"[0-9a-f]{20}"$'
    Cache-Control:
      description: '`no-cache`: keep the file, but revalidate it each time (by ETag).'
      schema:
        type: string
        const: no-cache
    Content-Security-Policy:
      description: The same-origin policy of every reply; the page has no inline script or style.
      schema:
        type: string
        const: "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self'; connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'"
    Vary:
      description: '`Origin`, when CORS origins are configured (the reply depends on the request''s Origin); `Accept-Encoding` after it on a reply of 1024 bytes or more (gzip''ed when the request takes gzip).'
      schema:
        type: string
        enum: [Origin, Accept-Encoding, 'Origin, Accept-Encoding']
    VaryAccept:
      description: '`Accept` (the analyze reply is JSON or CSV by the request''s Accept), after `Origin` when CORS origins are configured, and before `Accept-Encoding` on a reply of 1024 bytes or more.'
      schema:
        type: string
        enum: [Accept, 'Origin, Accept', 'Accept, Accept-Encoding', 'Origin, Accept, Accept-Encoding']
    Access-Control-Allow-Origin:
      description: The request's Origin (or `*`), when it is one of the `--cors-origin` values; absent otherwise.
      schema:
        type: string
    Access-Control-Allow-Headers:
      description: Always `Content-Type`, for an allowed Origin.
      schema:
        type: string
        const: Content-Type
    Access-Control-Max-Age:
      description: How long a browser may cache the preflight, in seconds (600), for an allowed Origin.
      schema:
        type: string
        const: '600'
    Retry-After:
      description: Seconds after which the request may be sent again (`1`).
      schema:
        type: string
        const: '1'
  responses:
    HeadOk:
      description: The headers the GET reply would have, without its body.
      headers:
        X-Content-Type-Options:
          $ref: '#/components/headers/X-Content-Type-Options'
    PreflightPost:
      description: CORS preflight answer. The CORS headers are there only when CORS is configured and the request's Origin is allowed.
      headers:
        Allow:
          description: '`POST, OPTIONS`.'
          schema:
            type: string
            const: POST, OPTIONS
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Allow-Methods:
          description: '`POST, OPTIONS`, for an allowed Origin.'
          schema:
            type: string
            const: POST, OPTIONS
        Access-Control-Allow-Headers:
          $ref: '#/components/headers/Access-Control-Allow-Headers'
        Access-Control-Max-Age:
          $ref: '#/components/headers/Access-Control-Max-Age'
        Vary:
          $ref: '#/components/headers/Vary'
    PreflightGet:
      description: CORS preflight answer. The CORS headers are there only when CORS is configured and the request's Origin is allowed.
      headers:
        Allow:
          description: '`GET, HEAD, OPTIONS`.'
          schema:
            type: string
            const: GET, HEAD, OPTIONS
        Access-Control-Allow-Origin:
          $ref: '#/components/headers/Access-Control-Allow-Origin'
        Access-Control-Allow-Methods:
          description: '`GET, HEAD, OPTIONS`, for an allowed Origin.'
          schema:
            type: string
            const: GET, HEAD, OPTIONS
        Access-Control-Allow-Headers:
          $ref: '#/components/headers/Access-Control-Allow-Headers'
        Access-Control-Max-Age:
          $ref: '#/components/headers/Access-Control-Max-Age'
        Vary:
          $ref: '#/components/headers/Vary'
    BadRequest:
      description: The request is not valid JSON, does not match schemas/request.json, or breaks a physical rule (`invalid_vehicle`, with `rule`); or its Transfer-Encoding is not exactly `chunked`. Every error found is listed (at most 32).
      content:
        application/json:
          schema:
            $ref: ../schemas/error.json
          examples:
            invalidRequest:
              summary: Errors of the request's form
              value:
                {
                  "error": {
                    "code": "unknown_field",
                    "message": "is not a field of this object",
                    "pointer": "/vehicle/colour"
                  },
                  "errors": [
                    {
                      "code": "unknown_field",
                      "message": "is not a field of this object",
                      "pointer": "/vehicle/colour"
                    },
                    {
                      "code": "invalid_value",
                      "message": "must be one of: conical, tangent_ogive, secant_ogive, elliptical, parabolic, power_series, haack, von_karman, lv_haack",
                      "pointer": "/vehicle/nose/shape"
                    },
                    {
                      "code": "missing_field",
                      "message": "is required",
                      "pointer": "/vehicle/nose/diameter"
                    },
                    {
                      "code": "unknown_field",
                      "message": "is not a field of a tube",
                      "pointer": "/vehicle/body/0/aft_diameter"
                    },
                    {
                      "code": "out_of_range",
                      "message": "must hold 1 to 8 entries (got 0)",
                      "pointer": "/vehicle/fin_sets"
                    },
                    {
                      "code": "out_of_range",
                      "message": "must not be less than from (1)",
                      "pointer": "/conditions/mach/to"
                    }
                  ]
                }
            invalidVehicle:
              summary: A vehicle that breaks physical rules
              value:
                {
                  "error": {
                    "code": "invalid_vehicle",
                    "message": "must be greater than zero (got 0 mm)",
                    "pointer": "/vehicle/fin_sets/0/span",
                    "rule": "not_positive"
                  },
                  "errors": [
                    {
                      "code": "invalid_vehicle",
                      "message": "must be greater than zero (got 0 mm)",
                      "pointer": "/vehicle/fin_sets/0/span",
                      "rule": "not_positive"
                    },
                    {
                      "code": "invalid_vehicle",
                      "message": "puts the root chord's trailing edge past the aft end of the body (root trailing edge at 340 mm; the body ends at 300 mm)",
                      "pointer": "/vehicle/fin_sets/0/position",
                      "rule": "fins_off_aft_end"
                    }
                  ]
                }
            invalidJson:
              summary: Malformed JSON
              value:
                {
                  "error": {"code": "invalid_json", "message": "malformed JSON at line 1, column 13 (byte 12)", "pointer": "", "line": 1, "column": 13},
                  "errors": [
                    {
                      "code": "invalid_json",
                      "message": "malformed JSON at line 1, column 13 (byte 12)",
                      "pointer": "",
                      "line": 1,
                      "column": 13
                    }
                  ]
                }
            badTransferEncoding:
              summary: Transfer-Encoding other than chunked
              value:
                {
                  "error": {
                    "code": "bad_transfer_encoding",
                    "message": "Transfer-Encoding must be exactly 'chunked'",
                    "pointer": ""
                  },
                  "errors": [
                    {
                      "code": "bad_transfer_encoding",
                      "message": "Transfer-Encoding must be exactly 'chunked'",
                      "pointer": ""
                    }
                  ]
                }
    BadTransferEncoding:
      description: The request's Transfer-Encoding is not exactly `chunked`.
      content:
        application/json:
          schema:
            $ref: ../schemas/error.json
          examples:
            badTransferEncoding:
              summary: Transfer-Encoding other than chunked
              value:
                {
                  "error": {
                    "code": "bad_transfer_encoding",
                    "message": "Transfer-Encoding must be exactly 'chunked'",
                    "pointer": ""
                  },
                  "errors": [
                    {
                      "code": "bad_transfer_encoding",
                      "message": "Transfer-Encoding must be exactly 'chunked'",
                      "pointer": ""
                    }
                  ]
                }
    NotFound:
      description: No such schema (or no such path).
      content:
        application/json:
          schema:
            $ref: ../schemas/error.json
          examples:
            notFound:
              summary: Unknown resource
              value:
                {
                  "error": {"code": "not_found", "message": "no such resource", "pointer": ""},
                  "errors": [{"code": "not_found", "message": "no such resource", "pointer": ""}]
                }
    NotFoundHead:
      description: No such schema (or no such path); headers only.
    MethodNotAllowed:
      description: The path serves POST and OPTIONS only.
      headers:
        Allow:
          description: '`POST, OPTIONS`.'
          schema:
            type: string
            const: POST, OPTIONS
      content:
        application/json:
          schema:
            $ref: ../schemas/error.json
          examples:
            methodNotAllowed:
              summary: GET on a POST route
              value:
                {
                  "error": {
                    "code": "method_not_allowed",
                    "message": "method not allowed on this resource (see the Allow header)",
                    "pointer": ""
                  },
                  "errors": [
                    {
                      "code": "method_not_allowed",
                      "message": "method not allowed on this resource (see the Allow header)",
                      "pointer": ""
                    }
                  ]
                }
    MethodNotAllowedGet:
      description: The path serves GET, HEAD and OPTIONS only.
      headers:
        Allow:
          description: '`GET, HEAD, OPTIONS`.'
          schema:
            type: string
            const: GET, HEAD, OPTIONS
      content:
        application/json:
          schema:
            $ref: ../schemas/error.json
          examples:
            methodNotAllowed:
              summary: PUT on a GET route
              value:
                {
                  "error": {
                    "code": "method_not_allowed",
                    "message": "method not allowed on this resource (see the Allow header)",
                    "pointer": ""
                  },
                  "errors": [
                    {
                      "code": "method_not_allowed",
                      "message": "method not allowed on this resource (see the Allow header)",
                      "pointer": ""
                    }
                  ]
                }
    ContentTooLarge:
      description: The request body is larger than `--max-body` (default 262144 bytes). Sent without reading the body; the connection is closed.
      content:
        application/json:
          schema:
            $ref: ../schemas/error.json
          examples:
            bodyTooLarge:
              summary: Body over the limit
              value:
                {
                  "error": {
                    "code": "body_too_large",
                    "message": "the request body is larger than 262144 bytes",
                    "pointer": ""
                  },
                  "errors": [
                    {
                      "code": "body_too_large",
                      "message": "the request body is larger than 262144 bytes",
                      "pointer": ""
                    }
                  ]
                }
    UnsupportedMediaType:
      description: The request's Content-Type is not `application/json` (parameters such as `; charset=utf-8` are allowed, any case).
      content:
        application/json:
          schema:
            $ref: ../schemas/error.json
          examples:
            unsupportedMediaType:
              summary: A text/plain body
              value:
                {
                  "error": {
                    "code": "unsupported_media_type",
                    "message": "the request body must be application/json",
                    "pointer": ""
                  },
                  "errors": [
                    {
                      "code": "unsupported_media_type",
                      "message": "the request body must be application/json",
                      "pointer": ""
                    }
                  ]
                }
    OutOfMemory:
      description: An allocation failed while the request was handled (the daemon is short of memory). The request was not at fault; send it again after `Retry-After` seconds.
      headers:
        Retry-After:
          $ref: '#/components/headers/Retry-After'
      content:
        application/json:
          schema:
            $ref: ../schemas/error.json
          examples:
            outOfMemory:
              summary: An allocation failed
              value:
                {
                  "error": {"code": "out_of_memory", "message": "out of memory", "pointer": ""},
                  "errors": [{"code": "out_of_memory", "message": "out of memory", "pointer": ""}]
                }
    InternalError:
      description: The reply could not be produced (a reply over `--max-response`, or a result that is not finite).
      content:
        application/json:
          schema:
            $ref: ../schemas/error.json
          examples:
            internalError:
              summary: Reply over --max-response
              value:
                {
                  "error": {
                    "code": "internal_error",
                    "message": "the reply exceeds the output limit",
                    "pointer": ""
                  },
                  "errors": [
                    {
                      "code": "internal_error",
                      "message": "the reply exceeds the output limit",
                      "pointer": ""
                    }
                  ]
                }
