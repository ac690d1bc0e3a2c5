extends: ./support/good_task.yaml
name: template_recursive_macro
instruction: "{% macro say(x) %}{{ say(x) }}{% endmacro %}Pick up the {{ say(pick) }}."
