import { memo } from 'react';
import { BaseEdge, getSmoothStepPath, type EdgeProps } from '@xyflow/react';
import type { TaskFlowEdge } from './toFlow.ts';

/** A transition: orthogonal with rounded corners, styled by its kind (flow, error, branch, continuation). */
export const TransitionEdge = memo(function TransitionEdge(props: EdgeProps<TaskFlowEdge>) {
  const [path] = getSmoothStepPath({ ...props, borderRadius: 10, offset: 18 });
  return (
    <BaseEdge
      id={props.id}
      path={path}
      {...(props.markerEnd ? { markerEnd: props.markerEnd } : {})}
      interactionWidth={14}
    />
  );
});
