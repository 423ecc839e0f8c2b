import { useEffect, useMemo } from 'react';
import { useT } from '../i18n/useT.ts';
import { scenarioName, useScenario } from '../store/scenarioStore.ts';
import { useCatalogue } from '../store/catalogue.ts';

/**
 * The scenario at a glance: how much the model holds, and the fleet's skills × robots with the
 * locations where each robot can use each skill (thesis Table 4), read from the live KB.
 */
export function ScenarioPage() {
  const t = useT();
  const { dir, library, robots, locations, concepts, instances, refreshRobots } = useScenario();
  const names = useCatalogue();
  useEffect(() => {
    void refreshRobots();
  }, [refreshRobots]);
  const capabilities = useMemo(() => [...new Set(robots.flatMap((r) => Object.keys(r.skills)))], [robots]);
  const instanceName = (id: string) => instances.find((i) => i.id === id)?.name ?? id;
  const location = (id: string) => locations.find((l) => l.id === id);
  const locLabel = (id: string) => String(location(id)?.number ?? location(id)?.name ?? id);
  const userConcepts = concepts.filter((c) => !c.builtin);
  const counts: [number, string, string][] = [
    [userConcepts.length, t('scenario.concepts'), 'concepts'],
    [instances.length, t('scenario.instances'), 'instances'],
    [robots.length, t('scenario.robots'), 'robots'],
    [locations.length, t('scenario.locations'), 'locations'],
    [library.length, t('scenario.tasks'), 'tasks'],
  ];
  return (
    <div className="page" data-testid="view.scenario">
      <div className="page-inner">
        <h1>
          {t('scenario.title')} {scenarioName(dir)}
        </h1>
        <p className="sub">
          <code>{dir}</code>
        </p>
        <div className="cards">
          {counts.map(([n, label, key]) => (
            <div className="card" key={key}>
              <b data-testid={`count.${key}`}>{n}</b>
              <span>{label}</span>
            </div>
          ))}
        </div>

        <section className="section">
          <header>
            <h2>{t('scenario.fleet')}</h2>
            <p>{t('scenario.fleetHelp')}</p>
          </header>
          <div className="table-wrap">
            <table className="grid" data-testid="fleet.skills">
              <thead>
                <tr>
                  <th>{t('scenario.skill')}</th>
                  {robots.map((r) => (
                    <th key={r.id} data-testid={`fleet.robot.${r.id}`}>
                      <div className="robot-head">
                        <span>{instanceName(r.id)}</span>
                        <small>
                          <span className={`dot ${r.online ? 'online' : 'offline'}`} />
                          {r.online ? t('scenario.online') : t('scenario.offline')}
                          {typeof r.location === 'string'
                            ? ` · ${t('scenario.at', { location: location(r.location)?.name ?? r.location })}`
                            : ''}
                        </small>
                      </div>
                    </th>
                  ))}
                </tr>
              </thead>
              <tbody>
                {capabilities.map((cap) => (
                  <tr key={cap} data-testid={`fleet.skill.${cap}`}>
                    <th>{names.skillLabel(cap)}</th>
                    {robots.map((r) => {
                      const at = r.skills[cap];
                      return (
                        <td key={r.id}>
                          {at ? (
                            <span className="loc-chips">
                              {at.map((l) => (
                                <span className="loc-chip" key={l} title={location(l)?.name ?? l}>
                                  {locLabel(l)}
                                </span>
                              ))}
                            </span>
                          ) : (
                            <span className="muted">–</span>
                          )}
                        </td>
                      );
                    })}
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
        </section>

        <section className="section">
          <header>
            <h2>{t('scenario.locationList')}</h2>
          </header>
          <div className="table-wrap">
            <table className="grid" data-testid="scenario.locations">
              <thead>
                <tr>
                  <th>{t('scenario.number')}</th>
                  <th>{t('scenario.name')}</th>
                  <th>{t('scenario.zones')}</th>
                  <th>{t('scenario.position')}</th>
                </tr>
              </thead>
              <tbody>
                {locations.map((l) => (
                  <tr key={l.id}>
                    <td>{l.number !== undefined ? <span className="loc-chip">{l.number}</span> : null}</td>
                    <th>
                      {l.name} {l.name !== l.id ? <code className="muted">{l.id}</code> : null}
                    </th>
                    <td>{l.zones.join(', ')}</td>
                    <td className="mono">{l.position ? `${l.position[0]}, ${l.position[1]}` : '–'}</td>
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
        </section>
      </div>
    </div>
  );
}
