extends: ./support/good_taks.yaml
name: missing_file_did_you_mean
