"""Processing models built in tests, the way the Model Designer builds them."""


def build_model(inputs, children):
    """A validated model with point cloud ``inputs`` (names) and ``children``: a list of
    (child id, algorithm id, {parameter: source}, output name or None), where a source is
    ``("input", name)``, ``("child", child id, output)`` or a static value. The child's OUTPUT
    becomes the model output ``<child id>:<output name>``."""
    from qgis.core import (
        QgsProcessingModelAlgorithm,
        QgsProcessingModelChildAlgorithm,
        QgsProcessingModelChildParameterSource,
        QgsProcessingModelOutput,
        QgsProcessingModelParameter,
        QgsProcessingParameterPointCloudLayer,
    )

    model = QgsProcessingModelAlgorithm("test model", "test")
    for name in inputs:
        model.addModelParameter(
            QgsProcessingParameterPointCloudLayer(name, name), QgsProcessingModelParameter(name)
        )
    for child_id, algorithm_id, sources, output_name in children:
        child = QgsProcessingModelChildAlgorithm(algorithm_id)
        child.setChildId(child_id)
        for parameter, source in sources.items():
            if isinstance(source, tuple) and source[0] == "input":
                value = QgsProcessingModelChildParameterSource.fromModelParameter(source[1])
            elif isinstance(source, tuple) and source[0] == "child":
                value = QgsProcessingModelChildParameterSource.fromChildOutput(*source[1:])
            else:
                value = QgsProcessingModelChildParameterSource.fromStaticValue(source)
            child.addParameterSources(parameter, [value])
        if output_name:
            output = QgsProcessingModelOutput(output_name, output_name)
            output.setChildOutputName("OUTPUT")
            child.setModelOutputs({output_name: output})
        model.addChildAlgorithm(child)
    model.updateDestinationParameters()
    ok, errors = model.validate()
    assert ok, errors
    return model
