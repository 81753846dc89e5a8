# Fuzz finding (scenario reader): a YAML complex key ("? ...") where the reader expects a name;
# as<std::string>() threw YAML::BadConversion (internal error). Now: file:line: field: reason.
scenario: complex_mapping_key
robot: ../../../../robots/pd1991_fixed_2link.yaml
? [terms, law]
: pd
